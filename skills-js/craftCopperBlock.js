skill({
  category: "craft",
  description: "Crafts a block of copper at a crafting table from 9 copper ingots, smelting, " +
    "mining and crafting whatever is missing first. Yields 1 copper_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "copper_ingot", count: 9, via: "smeltAllRawCopper" },
  ],
  yields: [{ item: "copper_block" }],
});
async function craftCopperBlock(bot) {
  return (await gatherRequirements(bot, craftCopperBlock)) && (await craftItem(bot, "copper_block", 1));
}
