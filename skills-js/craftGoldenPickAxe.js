skill({
  category: "craft",
  description: "Crafts a golden pickaxe at a crafting table from 3 gold ingots and 2 sticks, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 golden_pickaxe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 3, via: "smeltAllRawGold" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "golden_pickaxe" }],
});
async function craftGoldenPickAxe(bot) {
  return (await gatherRequirements(bot, craftGoldenPickAxe)) && (await craftItem(bot, "golden_pickaxe", 1));
}
