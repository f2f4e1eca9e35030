skill({
  category: "craft",
  description: "Crafts a diamond hoe at a crafting table from 2 diamonds and 2 sticks, mining " +
    "and crafting whatever is missing first. Yields 1 diamond_hoe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 2, via: "mineDiamond" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "diamond_hoe" }],
});
async function craftDiamondHoe(bot) {
  return (await gatherRequirements(bot, craftDiamondHoe)) && (await craftItem(bot, "diamond_hoe", 1));
}
