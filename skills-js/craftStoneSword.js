skill({
  category: "craft",
  description: "Crafts a stone sword at a crafting table from 2 cobblestone (or cobbled " +
    "deepslate or blackstone) and 1 stick, mining and crafting whatever is missing first. Yields " +
    "1 stone_sword.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: ["cobblestone", "cobbled_deepslate", "blackstone"], count: 2, via: "mineCobblestone" },
    { item: "stick", count: 1, via: "craftSticks" },
  ],
  yields: [{ item: "stone_sword" }],
});
async function craftStoneSword(bot) {
  return (await gatherRequirements(bot, craftStoneSword)) && (await craftItem(bot, "stone_sword", 1));
}
