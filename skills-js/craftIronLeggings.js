skill({
  category: "craft",
  description: "Crafts iron leggings at a crafting table from 7 iron ingots, smelting, mining " +
    "and crafting whatever is missing first. Yields 1 iron_leggings.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 7, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "iron_leggings" }],
});
async function craftIronLeggings(bot) {
  return (await gatherRequirements(bot, craftIronLeggings)) && (await craftItem(bot, "iron_leggings", 1));
}
