skill({
  category: "craft",
  description: "Crafts an iron hoe at a crafting table from 2 iron ingots and 2 sticks, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 iron_hoe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 2, via: "smeltAllRawIron" },
    { item: "stick", count: 2, via: "craftSticks" },
  ],
  yields: [{ item: "iron_hoe" }],
});
async function craftIronHoe(bot) {
  return (await gatherRequirements(bot, craftIronHoe)) && (await craftItem(bot, "iron_hoe", 1));
}
