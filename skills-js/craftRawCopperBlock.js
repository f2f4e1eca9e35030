skill({
  category: "craft",
  description: "Crafts a block of raw copper at a crafting table from 9 raw copper, mining and " +
    "crafting whatever is missing first. Yields 1 raw_copper_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "raw_copper", count: 9, via: "mineCopperOre" },
  ],
  yields: [{ item: "raw_copper_block" }],
});
async function craftRawCopperBlock(bot) {
  return (await gatherRequirements(bot, craftRawCopperBlock)) && (await craftItem(bot, "raw_copper_block", 1));
}
