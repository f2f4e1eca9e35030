skill({
  category: "craft",
  description: "Crafts 16 iron bars at a crafting table from 6 iron ingots, smelting, mining and " +
    "crafting whatever is missing first. Yields 16 iron_bars.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 6, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "iron_bars", count: 16 }],
});
async function craftIronBars(bot) {
  return (await gatherRequirements(bot, craftIronBars)) && (await craftItem(bot, "iron_bars", 16));
}
