skill({
  category: "craft",
  description: "Crafts a block of emerald at a crafting table from 9 emeralds, mining and " +
    "crafting whatever is missing first. Yields 1 emerald_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "emerald", count: 9, via: "mineEmerald" },
  ],
  yields: [{ item: "emerald_block" }],
});
async function craftEmeraldBlock(bot) {
  return (await gatherRequirements(bot, craftEmeraldBlock)) && (await craftItem(bot, "emerald_block", 1));
}
