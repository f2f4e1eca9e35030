skill({
  category: "craft",
  description: "Crafts a golden axe at a crafting table from 3 gold ingots and 2 sticks, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 golden_axe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 3, via: "smeltAllRawGold" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "golden_axe" }],
});
async function craftGoldenAxe(bot) {
  return (await gatherRequirements(bot, craftGoldenAxe)) && (await craftItem(bot, "golden_axe", 1));
}
