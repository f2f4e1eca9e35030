skill({
  category: "craft",
  description: "Crafts a dropper at a crafting table from 7 cobblestone and 1 redstone dust, " +
    "mining and crafting whatever is missing first. Yields 1 dropper.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "cobblestone", count: 7, via: "mineCobblestone" },
    { item: "redstone", count: 1, via: "mineRedstoneOre" },
  ],
  yields: [{ item: "dropper" }],
});
async function craftDropper(bot) {
  return (await gatherRequirements(bot, craftDropper)) && (await craftItem(bot, "dropper", 1));
}
