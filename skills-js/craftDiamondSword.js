skill({
  category: "craft",
  description: "Crafts a diamond sword at a crafting table from 2 diamonds and 1 stick, mining " +
    "and crafting whatever is missing first. Yields 1 diamond_sword.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 2, via: "mineDiamond" },
    { item: "stick", count: 1, via: "craftSticks" },
  ],
  yields: [{ item: "diamond_sword" }],
});
async function craftDiamondSword(bot) {
  return (await gatherRequirements(bot, craftDiamondSword)) && (await craftItem(bot, "diamond_sword", 1));
}
