skill({
  category: "craft",
  description: "Crafts a clock at a crafting table from 4 gold ingots and 1 redstone dust, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 clock.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 4, via: "smeltAllRawGold" },
    { item: "redstone", count: 1, via: "mineRedstoneOre" },
  ],
  yields: [{ item: "clock" }],
});
async function craftClock(bot) {
  return (await gatherRequirements(bot, craftClock)) && (await craftItem(bot, "clock", 1));
}
