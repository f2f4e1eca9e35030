skill({
  category: "craft",
  description: "Crafts a block of raw gold at a crafting table from 9 raw gold, mining and " +
    "crafting whatever is missing first. Yields 1 raw_gold_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "raw_gold", count: 9, via: "mineGoldOre" },
  ],
  yields: [{ item: "raw_gold_block" }],
});
async function craftRawGoldBlock(bot) {
  return (await gatherRequirements(bot, craftRawGoldBlock)) && (await craftItem(bot, "raw_gold_block", 1));
}
