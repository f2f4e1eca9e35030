skill({
  category: "craft",
  description: "Crafts a golden hoe at a crafting table from 2 gold ingots and 2 sticks, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 golden_hoe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 2, via: "smeltAllRawGold" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "golden_hoe" }],
});
async function craftGoldenHoe(bot) {
  return (await gatherRequirements(bot, craftGoldenHoe)) && (await craftItem(bot, "golden_hoe", 1));
}
