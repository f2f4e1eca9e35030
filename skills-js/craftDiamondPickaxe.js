skill({
  category: "craft",
  description: "Crafts a diamond pickaxe at a crafting table from 3 diamonds and 2 sticks, " +
    "mining and crafting whatever is missing first. Yields 1 diamond_pickaxe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 3, via: "mineDiamond" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "diamond_pickaxe" }],
});
async function craftDiamondPickaxe(bot) {
  return (await gatherRequirements(bot, craftDiamondPickaxe)) && (await craftItem(bot, "diamond_pickaxe", 1));
}
