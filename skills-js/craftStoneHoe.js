skill({
  category: "craft",
  description: "Crafts a stone hoe at a crafting table from 2 cobblestone (or cobbled deepslate " +
    "or blackstone) and 2 sticks, mining and crafting whatever is missing first. Yields 1 " +
    "stone_hoe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: ["cobblestone", "cobbled_deepslate", "blackstone"], count: 2, via: "mineCobblestone" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "stone_hoe" }],
});
async function craftStoneHoe(bot) {
  return (await gatherRequirements(bot, craftStoneHoe)) && (await craftItem(bot, "stone_hoe", 1));
}
