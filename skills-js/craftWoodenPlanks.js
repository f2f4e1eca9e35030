skill({
  category: "craft",
  description: "Crafts planks from logs, four per log, of the wood the inventory has; mines " +
    "a log first when there is none. Yields 4 planks per run.",
  requires: [{ item: "*_log", via: "mineWoodLog" }],
  yields: [{ item: "*_planks", count: 4 }],
  batch: true,
});
async function craftWoodenPlanks(bot, count = 1) {
  if (!(await gatherRequirements(bot, craftWoodenPlanks, count))) return false;
  const log = bot.inventory.items().find((item) => item.name.endsWith("_log") && mcData.itemsByName[item.name.replace(/^stripped_/, "").replace(/_log$/, "_planks")]);
  const planks = log.name.replace(/^stripped_/, "").replace(/_log$/, "_planks");
  return await craftItem(bot, planks, 4 * count);
}
