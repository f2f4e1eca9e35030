skill({
  category: "craft",
  description: "Crafts diamond leggings at a crafting table from 7 diamonds, mining and crafting " +
    "whatever is missing first. Yields 1 diamond_leggings.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 7, via: "mineDiamond" },
  ],
  yields: [{ item: "diamond_leggings" }],
});
async function craftDiamondLeggings(bot) {
  return (await gatherRequirements(bot, craftDiamondLeggings)) && (await craftItem(bot, "diamond_leggings", 1));
}
