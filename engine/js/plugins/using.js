// Using things: `activateItem` / `deactivateItem`, `consume` (eat or drink what is held),
// `activateBlock` (right-click a block).
const EAT_WAIT_TICKS = 60; // vanilla eating takes 32 ticks; leave room for the server
const ALWAYS_EDIBLE = ["golden_apple", "enchanted_golden_apple", "chorus_fruit", "honey_bottle", "milk_bucket", "potion"];

export function inject(bot, ops, { Vec3 }) {
  bot.activateItem = async (offHand = false) => {
    await ops.op_odyssey_activate_item(Boolean(offHand));
  };
  bot.deactivateItem = async () => {
    await ops.op_odyssey_deactivate_item();
  };

  /** Eats or drinks the held item and resolves once the server has applied it. */
  bot.consume = async () => {
    const held = bot.heldItem;
    if (!held) throw new Error("cannot eat: the bot holds nothing");
    const edible = bot.registry.foods[held.type] || ALWAYS_EDIBLE.includes(held.name);
    if (!edible) throw new Error(`cannot eat ${held.name}: it is not food`);
    if (bot.food >= 20 && !ALWAYS_EDIBLE.includes(held.name)) {
      throw new Error(`cannot eat ${held.name}: the bot is not hungry`);
    }
    const [count, food] = [held.count, bot.food];
    await ops.op_odyssey_activate_item(false);
    for (let tick = 0; tick < EAT_WAIT_TICKS; tick++) {
      if (bot.food > food || (bot.heldItem?.type === held.type ? bot.heldItem.count : 0) < count) return;
      await bot.waitForTicks(1);
    }
    throw new Error(`the server did not let the bot eat ${held.name}`);
  };

  bot.activateBlock = async (block) => {
    if (!block || !block.position) throw new TypeError("bot.activateBlock expects a block, e.g. bot.blockAt(position)");
    await ops.op_odyssey_activate_block(new Vec3(block.position).floored());
  };
}
