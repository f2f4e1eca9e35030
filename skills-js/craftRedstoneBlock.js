skill({
  category: "craft",
  description: "Crafts a block of redstone at a crafting table from 9 redstone dust, mining and " +
    "crafting whatever is missing first. Yields 1 redstone_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "redstone", count: 9, via: "mineRedstoneOre" },
  ],
  yields: [{ item: "redstone_block" }],
});
async function craftRedstoneBlock(bot) {
  return (await gatherRequirements(bot, craftRedstoneBlock)) && (await craftItem(bot, "redstone_block", 1));
}
