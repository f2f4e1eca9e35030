skill({
  category: "collect",
  description: "Milks a cow (or mooshroom or goat) within 48 blocks, exploring when none is " +
    "near: walks up to it and uses an empty bucket on it, trying another animal when one " +
    "gives nothing (a calf). Crafts a bucket first when there is none. Yields 1 milk_bucket.",
  requires: [{ item: "bucket", via: "craftBucket" }],
  yields: [{ item: "milk_bucket" }],
});
async function collectMilkWithBucket(bot) {
  if (!(await gatherRequirements(bot, collectMilkWithBucket))) return false;
  const before = bot.inventory.count("milk_bucket");
  const tried = new Set();
  for (let attempt = 0; attempt < 3; attempt++) {
    const cow = await findEntityOrExplore(bot, ["cow", "mooshroom", "goat"], (entity) => !tried.has(entity.id));
    if (!cow) return false;
    tried.add(cow.id);
    const { x, y, z } = cow.position;
    await bot.pathfinder.goto(new GoalNear(x, y, z, 2)).catch(() => {});
    const bucket = bot.inventory.findInventoryItem("bucket");
    if (!bucket) {
      bot.chat("I cannot collect milk_bucket because I need: 1 more bucket");
      return false;
    }
    await bot.equip(bucket, "hand");
    const target = bot.entities[cow.id] ?? cow;
    await bot.lookAt(target.position.offset(0, 1, 0));
    try {
      await bot.activateEntity(target);
    } catch (err) {
      // Seen out of reach for a moment while its position updates: the next attempt may retry it.
      tried.delete(cow.id);
      await bot.waitForTicks(4);
      continue;
    }
    for (let tick = 0; tick < 20 && bot.inventory.count("milk_bucket") <= before; tick++) await bot.waitForTicks(1);
    if (bot.inventory.count("milk_bucket") > before) {
      bot.chat("I collected 1 milk_bucket");
      return true;
    }
  }
  bot.chat("I could not milk a cow: none of those I tried gave milk");
  return false;
}
