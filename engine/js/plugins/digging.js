// Digging: `dig` breaks a block with what is held, and resolves once the server has it gone.

export function inject(bot, ops, { Vec3 }) {
  bot.dig = async (block) => {
    if (!block || !block.position) {
      throw new TypeError("bot.dig expects a block, e.g. bot.blockAt(position)");
    }
    await ops.op_odyssey_dig(new Vec3(block.position).floored());
  };
}
