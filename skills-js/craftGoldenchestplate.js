skill({
  category: "craft",
  description: "Crafts a golden chestplate at a crafting table from 8 gold ingots, smelting, " +
    "mining and crafting whatever is missing first. Yields 1 golden_chestplate.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 8, via: "smeltAllRawGold" },
  ],
  yields: [{ item: "golden_chestplate" }],
});
async function craftGoldenchestplate(bot) {
  return (await gatherRequirements(bot, craftGoldenchestplate)) && (await craftItem(bot, "golden_chestplate", 1));
}
