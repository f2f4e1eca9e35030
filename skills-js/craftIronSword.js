skill({
  category: "craft",
  description: "Crafts an iron sword at a crafting table from 2 iron ingots and 1 stick, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 iron_sword.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 2, via: "smeltAllRawIron" },
    { item: "stick", count: 1, via: "craftSticks" },
  ],
  yields: [{ item: "iron_sword" }],
});
async function craftIronSword(bot) {
  return (await gatherRequirements(bot, craftIronSword)) && (await craftItem(bot, "iron_sword", 1));
}
