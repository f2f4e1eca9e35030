skill({
  category: "craft",
  description: "Crafts an iron axe at a crafting table from 3 iron ingots and 2 sticks, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 iron_axe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 3, via: "smeltAllRawIron" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "iron_axe" }],
});
async function craftIronAxe(bot) {
  return (await gatherRequirements(bot, craftIronAxe)) && (await craftItem(bot, "iron_axe", 1));
}
