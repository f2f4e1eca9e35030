skill({
  category: "craft",
  description: "Crafts a block of diamond at a crafting table from 9 diamonds, mining and " +
    "crafting whatever is missing first. Yields 1 diamond_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 9, via: "mineDiamond" },
  ],
  yields: [{ item: "diamond_block" }],
});
async function craftDiamondBlock(bot) {
  return (await gatherRequirements(bot, craftDiamondBlock)) && (await craftItem(bot, "diamond_block", 1));
}
