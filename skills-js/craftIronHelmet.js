skill({
  category: "craft",
  description: "Crafts an iron helmet at a crafting table from 5 iron ingots, smelting, mining " +
    "and crafting whatever is missing first. Yields 1 iron_helmet.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 5, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "iron_helmet" }],
});
async function craftIronHelmet(bot) {
  return (await gatherRequirements(bot, craftIronHelmet)) && (await craftItem(bot, "iron_helmet", 1));
}
