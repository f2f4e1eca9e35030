skill({
  category: "craft",
  description: "Crafts a stone shovel at a crafting table from 1 cobblestone (or cobbled " +
    "deepslate or blackstone) and 2 sticks, mining and crafting whatever is missing first. " +
    "Yields 1 stone_shovel.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: ["cobblestone", "cobbled_deepslate", "blackstone"], count: 1, via: "mineCobblestone" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "stone_shovel" }],
});
async function craftStoneShovel(bot) {
  return (await gatherRequirements(bot, craftStoneShovel)) && (await craftItem(bot, "stone_shovel", 1));
}
