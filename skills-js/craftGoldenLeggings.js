skill({
  category: "craft",
  description: "Crafts golden leggings at a crafting table from 7 gold ingots, smelting, mining " +
    "and crafting whatever is missing first. Yields 1 golden_leggings.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 7, via: "smeltAllRawGold" },
  ],
  yields: [{ item: "golden_leggings" }],
});
async function craftGoldenLeggings(bot) {
  return (await gatherRequirements(bot, craftGoldenLeggings)) && (await craftItem(bot, "golden_leggings", 1));
}
