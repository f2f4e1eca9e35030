skill({
  category: "craft",
  description: "Crafts diamond boots at a crafting table from 4 diamonds, mining and crafting " +
    "whatever is missing first. Yields 1 diamond_boots.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 4, via: "mineDiamond" },
  ],
  yields: [{ item: "diamond_boots" }],
});
async function craftDiamondBoots(bot) {
  return (await gatherRequirements(bot, craftDiamondBoots)) && (await craftItem(bot, "diamond_boots", 1));
}
