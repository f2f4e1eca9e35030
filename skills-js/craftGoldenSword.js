skill({
  category: "craft",
  description: "Crafts a golden sword at a crafting table from 2 gold ingots and 1 stick, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 golden_sword.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 2, via: "smeltAllRawGold" },
    { item: "stick", count: 1, via: "craftSticks" },
  ],
  yields: [{ item: "golden_sword" }],
});
async function craftGoldenSword(bot) {
  return (await gatherRequirements(bot, craftGoldenSword)) && (await craftItem(bot, "golden_sword", 1));
}
