skill({
  category: "craft",
  description: "Crafts a diamond axe at a crafting table from 3 diamonds and 2 sticks, mining " +
    "and crafting whatever is missing first. Yields 1 diamond_axe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 3, via: "mineDiamond" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "diamond_axe" }],
});
async function craftDiamondAxe(bot) {
  return (await gatherRequirements(bot, craftDiamondAxe)) && (await craftItem(bot, "diamond_axe", 1));
}
