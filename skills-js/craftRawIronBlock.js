skill({
  category: "craft",
  description: "Crafts a block of raw iron at a crafting table from 9 raw iron, mining and " +
    "crafting whatever is missing first. Yields 1 raw_iron_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "raw_iron", count: 9, via: "mineIronOre" },
  ],
  yields: [{ item: "raw_iron_block" }],
});
async function craftRawIronBlock(bot) {
  return (await gatherRequirements(bot, craftRawIronBlock)) && (await craftItem(bot, "raw_iron_block", 1));
}
