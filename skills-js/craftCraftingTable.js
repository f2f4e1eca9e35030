skill({
  category: "craft",
  description: "Crafts a crafting table from four planks, making them first when short. " +
    "Yields 1 crafting_table, which crafting skills carry and place when they need it.",
  requires: [{ item: "*_planks", count: 4, via: "craftWoodenPlanks" }],
  yields: [{ item: "crafting_table" }],
});
async function craftCraftingTable(bot) {
  return (await gatherRequirements(bot, craftCraftingTable)) && (await craftItem(bot, "crafting_table", 1));
}
