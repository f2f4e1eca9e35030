skill({
  category: "craft",
  description: "Crafts a diamond helmet at a crafting table from 5 diamonds, mining and crafting " +
    "whatever is missing first. Yields 1 diamond_helmet.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 5, via: "mineDiamond" },
  ],
  yields: [{ item: "diamond_helmet" }],
});
async function craftDiamondHelmet(bot) {
  return (await gatherRequirements(bot, craftDiamondHelmet)) && (await craftItem(bot, "diamond_helmet", 1));
}
