skill({
  category: "primitive",
  description: "Walks onto the dropped items lying within `radius` blocks of `around` (the " +
    "bot's own position when not given), nearest first, so that the bot picks them up. " +
    "Returns how many item stacks it picked up.",
});
async function pickUpItems(bot, around = null, radius = 4) {
  const centre = around ? new Vec3(around.x, around.y, around.z) : bot.entity.position.clone();
  const tries = new Map();
  const lying = () => Object.values(bot.entities)
    .filter((entity) => entity.name === "item" && entity.position.distanceTo(centre) <= radius &&
      (tries.get(entity.id) ?? 0) < 2)
    .sort((a, b) => a.position.distanceTo(bot.entity.position) - b.position.distanceTo(bot.entity.position));
  let picked = 0;
  for (let round = 0; round < 16; round++) {
    const [item] = lying();
    if (!item) break;
    tries.set(item.id, (tries.get(item.id) ?? 0) + 1);
    // An item resting on farmland or a slab floors into that block: aim at the cell above.
    const at = item.position.offset(0, 0.25, 0).floored();
    if (bot.entity.position.floored().equals(at)) {
      // Standing on it without getting it: step off and back on.
      await bot.pathfinder.goto(new GoalInvert(new GoalBlock(at.x, at.y, at.z))).catch(() => {});
    }
    await bot.pathfinder.goto(new GoalBlock(at.x, at.y, at.z))
      .catch(() => bot.pathfinder.goto(new GoalNear(at.x, at.y, at.z, 1)).catch(() => {}));
    for (let tick = 0; tick < 20 && bot.entities[item.id]; tick += 2) await bot.waitForTicks(2);
    if (!bot.entities[item.id]) picked += 1;
  }
  return picked;
}
