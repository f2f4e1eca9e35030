// `bot.entity`: the bot's own entity, read live from the Minecraft client.

export function inject(bot, ops, { Vec3 }) {
  bot.entity = {
    get position() {
      return new Vec3(ops.op_odyssey_position());
    },
  };
}
