skill({
  category: "craft",
  description: "Crafts a golden helmet at a crafting table from 5 gold ingots, smelting, mining " +
    "and crafting whatever is missing first. Yields 1 golden_helmet.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 5, via: "smeltAllRawGold" },
  ],
  yields: [{ item: "golden_helmet" }],
});
async function craftGoldenHelmet(bot) {
  return (await gatherRequirements(bot, craftGoldenHelmet)) && (await craftItem(bot, "golden_helmet", 1));
}
