// `bot.collectBlock.collect`: walk to each block, equip the right tool, dig it and pick up
// what drops, as mineflayer-collectblock does.
const PICKUP_TICKS = 40;

export function inject(bot, _ops, { goals: { GoalBlock, GoalGetToBlock } }) {
  const itemTotal = () => bot.inventory.items().reduce((total, item) => total + item.count, 0);

  bot.collectBlock = {
    /** Collects one block or a list; returns how many were dug. */
    async collect(target, { count = Infinity, ignoreNoPath = false } = {}) {
      const targets = (Array.isArray(target) ? target : [target]).slice(0, count);
      let dug = 0;
      for (const block of targets) {
        const { x, y, z } = block.position;
        try {
          await bot.pathfinder.goto(new GoalGetToBlock(x, y, z));
        } catch (err) {
          if (ignoreNoPath) continue;
          throw err;
        }
        const current = bot.blockAt(block.position);
        if (!current || current.name !== block.name) continue; // gone meanwhile
        await bot.tool.equipForBlock(current);
        const before = itemTotal();
        await bot.dig(current);
        dug += 1;
        // The drop lands in the dug cell: step in and wait for the pickup.
        await bot.pathfinder.goto(new GoalBlock(x, y, z)).catch(() => {});
        for (let tick = 0; tick < PICKUP_TICKS && itemTotal() <= before; tick++) {
          await bot.waitForTicks(1);
        }
      }
      return dug;
    },
  };
}
