skill({
  category: "craft",
  description: "Crafts an iron pickaxe at a crafting table from 3 iron ingots and 2 sticks, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 iron_pickaxe.",
  requires: [
    { item: "iron_ingot", count: 3, via: "smeltAllRawIron" },
    { item: "stick", count: 2, via: "craftSticks" },
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
  ],
  yields: [{ item: "iron_pickaxe" }],
});
async function craftIronPickaxe(bot) {
  return (await gatherRequirements(bot, craftIronPickaxe)) && (await craftItem(bot, "iron_pickaxe", 1));
}
