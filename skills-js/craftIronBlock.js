skill({
  category: "craft",
  description: "Crafts a block of iron at a crafting table from 9 iron ingots, smelting, mining " +
    "and crafting whatever is missing first. Yields 1 iron_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 9, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "iron_block" }],
});
async function craftIronBlock(bot) {
  return (await gatherRequirements(bot, craftIronBlock)) && (await craftItem(bot, "iron_block", 1));
}
