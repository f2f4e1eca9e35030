skill({
  category: "craft",
  description: "Crafts a diamond chestplate at a crafting table from 8 diamonds, mining and " +
    "crafting whatever is missing first. Yields 1 diamond_chestplate.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 8, via: "mineDiamond" },
  ],
  yields: [{ item: "diamond_chestplate" }],
});
async function craftDiamondChestplate(bot) {
  return (await gatherRequirements(bot, craftDiamondChestplate)) && (await craftItem(bot, "diamond_chestplate", 1));
}
