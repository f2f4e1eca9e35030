skill({
  category: "craft",
  description: "Crafts a stone axe at a crafting table from 3 cobblestone (or cobbled deepslate " +
    "or blackstone) and 2 sticks, mining and crafting whatever is missing first. Yields 1 " +
    "stone_axe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: ["cobblestone", "cobbled_deepslate", "blackstone"], count: 3, via: "mineCobblestone" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "stone_axe" }],
});
async function craftStoneAxe(bot) {
  return (await gatherRequirements(bot, craftStoneAxe)) && (await craftItem(bot, "stone_axe", 1));
}
