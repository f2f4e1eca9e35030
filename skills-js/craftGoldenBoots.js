skill({
  category: "craft",
  description: "Crafts golden boots at a crafting table from 4 gold ingots, smelting, mining and " +
    "crafting whatever is missing first. Yields 1 golden_boots.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 4, via: "smeltAllRawGold" },
  ],
  yields: [{ item: "golden_boots" }],
});
async function craftGoldenBoots(bot) {
  return (await gatherRequirements(bot, craftGoldenBoots)) && (await craftItem(bot, "golden_boots", 1));
}
