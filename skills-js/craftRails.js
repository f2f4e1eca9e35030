skill({
  category: "craft",
  description: "Crafts 16 rails at a crafting table from 6 iron ingots and 1 stick, smelting, " +
    "mining and crafting whatever is missing first. Yields 16 rail.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 6, via: "smeltAllRawIron" },
    { item: "stick", count: 1, via: "craftSticks" },
  ],
  yields: [{ item: "rail", count: 16 }],
});
async function craftRails(bot) {
  return (await gatherRequirements(bot, craftRails)) && (await craftItem(bot, "rail", 16));
}
