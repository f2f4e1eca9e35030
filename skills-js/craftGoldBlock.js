skill({
  category: "craft",
  description: "Crafts a block of gold at a crafting table from 9 gold ingots, smelting, mining " +
    "and crafting whatever is missing first. Yields 1 gold_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "gold_ingot", count: 9, via: "smeltAllRawGold" },
  ],
  yields: [{ item: "gold_block" }],
});
async function craftGoldBlock(bot) {
  return (await gatherRequirements(bot, craftGoldBlock)) && (await craftItem(bot, "gold_block", 1));
}
