skill({
  category: "craft",
  description: "Crafts 4 sandstone stairs at a crafting table from 6 sandstone (or cut or " +
    "chiseled sandstone), collecting and crafting whatever is missing first. Yields 4 " +
    "sandstone_stairs.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: ["sandstone", "cut_sandstone", "chiseled_sandstone"],
      count: 6, via: "collectSandstone" },
  ],
  yields: [{ item: "sandstone_stairs", count: 4 }],
});
async function craftSandstoneStairs(bot) {
  return (await gatherRequirements(bot, craftSandstoneStairs)) && (await craftItem(bot, "sandstone_stairs", 4));
}
