skill({
  category: "craft",
  description: "Crafts a stone pickaxe at a crafting table from 3 cobblestone and 2 sticks, " +
    "making whatever is missing first. Yields 1 stone_pickaxe.",
  requires: [
    { item: "cobblestone", count: 3, via: "mineCobblestone" },
    { item: "stick", count: 2, via: "craftSticks" },
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
  ],
  yields: [{ item: "stone_pickaxe" }],
});
async function craftStonePickaxe(bot) {
  return (await gatherRequirements(bot, craftStonePickaxe)) && (await craftItem(bot, "stone_pickaxe", 1));
}
