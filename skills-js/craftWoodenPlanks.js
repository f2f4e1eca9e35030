skill({
  category: "craft",
  description: "Crafts planks from logs, four per log, of whichever woods the inventory has; " +
    "mines logs first when short. Yields 4 planks per run.",
  requires: [{ item: "*_log", via: "mineWoodLog" }],
  yields: [{ item: "*_planks", count: 4 }],
  batch: true,
});
async function craftWoodenPlanks(bot, count = 1) {
  if (!(await gatherRequirements(bot, craftWoodenPlanks, count))) return false;
  const planksOf = (log) => log.replace(/^stripped_/, "").replace(/_log$/, "_planks");
  let left = count;
  for (const log of bot.inventory.items().filter((item) => item.name.endsWith("_log") && mcData.itemsByName[planksOf(item.name)])) {
    const logs = Math.min(left, bot.inventory.count(log.name));
    if (logs > 0 && !(await craftItem(bot, planksOf(log.name), 4 * logs))) return false;
    left -= logs;
  }
  return left === 0;
}
