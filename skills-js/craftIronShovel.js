skill({
  category: "craft",
  description: "Crafts an iron shovel at a crafting table from 1 iron ingot and 2 sticks, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 iron_shovel.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 1, via: "smeltAllRawIron" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "iron_shovel" }],
});
async function craftIronShovel(bot) {
  return (await gatherRequirements(bot, craftIronShovel)) && (await craftItem(bot, "iron_shovel", 1));
}
