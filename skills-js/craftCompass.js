skill({
  category: "craft",
  description: "Crafts a compass at a crafting table from 4 iron ingots and 1 redstone dust, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 compass.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 4, via: "smeltAllRawIron" },
    { item: "redstone", count: 1, via: "mineRedstoneOre" },
  ],
  yields: [{ item: "compass" }],
});
async function craftCompass(bot) {
  return (await gatherRequirements(bot, craftCompass)) && (await craftItem(bot, "compass", 1));
}
