skill({
  category: "craft",
  description: "Crafts a chest at a crafting table from 8 planks, crafting whatever is missing " +
    "first. Yields 1 chest.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "*_planks", count: 8, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "chest" }],
});
async function craftChest(bot) {
  return (await gatherRequirements(bot, craftChest)) && (await craftItem(bot, "chest", 1));
}
