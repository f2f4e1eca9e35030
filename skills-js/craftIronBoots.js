skill({
  category: "craft",
  description: "Crafts iron boots at a crafting table from 4 iron ingots, smelting, mining and " +
    "crafting whatever is missing first. Yields 1 iron_boots.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 4, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "iron_boots" }],
});
async function craftIronBoots(bot) {
  return (await gatherRequirements(bot, craftIronBoots)) && (await craftItem(bot, "iron_boots", 1));
}
