skill({
  category: "craft",
  description: "Crafts a golden shovel at a crafting table from 1 gold ingot and 2 sticks, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 golden_shovel.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 1, via: "smeltAllRawGold" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "golden_shovel" }],
});
async function craftGoldenShovel(bot) {
  return (await gatherRequirements(bot, craftGoldenShovel)) && (await craftItem(bot, "golden_shovel", 1));
}
