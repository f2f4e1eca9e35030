skill({
  category: "craft",
  description: "Crafts a note block at a crafting table from 8 planks and 1 redstone dust, " +
    "mining and crafting whatever is missing first. Yields 1 note_block.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "redstone", count: 1, via: "mineRedstoneOre" },
    { item: "*_planks", count: 8, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "note_block" }],
});
async function craftNoteBlock(bot) {
  return (await gatherRequirements(bot, craftNoteBlock)) && (await craftItem(bot, "note_block", 1));
}
