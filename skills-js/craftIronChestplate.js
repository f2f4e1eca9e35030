skill({
  category: "craft",
  description: "Crafts an iron chestplate at a crafting table from 8 iron ingots, smelting, " +
    "mining and crafting whatever is missing first. Yields 1 iron_chestplate.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 8, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "iron_chestplate" }],
});
async function craftIronChestplate(bot) {
  return (await gatherRequirements(bot, craftIronChestplate)) && (await craftItem(bot, "iron_chestplate", 1));
}
