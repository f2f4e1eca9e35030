// `bot.collectBlock.collect`: walk to each block, equip the right tool, dig it and pick up
// what drops, as mineflayer-collectblock does.
const PICKUP_TICKS = 40;

export function inject(bot, _ops, { goals: { GoalBlock, GoalGetToBlock, GoalInvert } }) {
  const itemTotal = () => bot.inventory.items().reduce((total, item) => total + item.count, 0);

  const walkOnto = async (near) => {
    const drop = bot.nearestEntity((entity) => entity.name === "item" && entity.position.distanceTo(near) < 4);
    if (!drop) return;
    const at = drop.position.floored();
    const here = bot.entity.position.floored();
    if (here.equals(at)) await bot.pathfinder.goto(new GoalInvert(new GoalBlock(at.x, at.y, at.z))).catch(() => {});
    await bot.pathfinder.goto(new GoalBlock(at.x, at.y, at.z)).catch(() => {});
  };

  const collectDrop = async (drop) => {
    for (let tick = 0; tick < PICKUP_TICKS && bot.entities[drop.id]; tick++) {
      if (tick % 12 === 0) {
        const at = (bot.entities[drop.id] ?? drop).position.floored();
        await bot.pathfinder.goto(new GoalBlock(at.x, at.y, at.z)).catch(() => {});
      }
      await bot.waitForTicks(1);
    }
  };

  bot.collectBlock = {
    /** Collects one block or a list; returns how many were dug. */
    async collect(target, { count = Infinity, ignoreNoPath = false } = {}) {
      const targets = (Array.isArray(target) ? target : [target]).slice(0, count);
      let dug = 0;
      for (const block of targets) {
        // A dropped item (Voyager's killMob collects the drop it sees): walk onto it and wait
        // for the pickup.
        if (typeof block.getDroppedItem === "function") {
          await collectDrop(block);
          continue;
        }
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
        // Count what this block drops: drops of blocks the path dug through may still be
        // arriving, and must not pass for this one.
        const drops = bot.registry.blocks[current.type]?.drops ?? [];
        const dropTotal = drops.length > 0 ? () => drops.reduce((total, id) => total + bot.inventory.count(id), 0) : itemTotal;
        const before = dropTotal();
        await bot.dig(current);
        dug += 1;
        // The drop pops out of the dug cell and may bounce a block or two: step into the cell,
        // then walk onto the item entity that landed near it. Standing still on a drop is not
        // always enough for the server to hand it over, so each later try walks off and back.
        await bot.pathfinder.goto(new GoalBlock(x, y, z)).catch(() => {});
        for (let tick = 0; tick < PICKUP_TICKS && dropTotal() <= before; tick++) {
          await bot.waitForTicks(1);
          if (tick % 12 === 11) await walkOnto(block.position);
        }
      }
      return dug;
    },
  };
}
