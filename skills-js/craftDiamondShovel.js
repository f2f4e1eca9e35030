skill({
  category: "craft",
  description: "Crafts a diamond shovel at a crafting table from 1 diamond and 2 sticks, mining " +
    "and crafting whatever is missing first. Yields 1 diamond_shovel.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 1, via: "mineDiamond" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "diamond_shovel" }],
});
async function craftDiamondShovel(bot) {
  return (await gatherRequirements(bot, craftDiamondShovel)) && (await craftItem(bot, "diamond_shovel", 1));
}
