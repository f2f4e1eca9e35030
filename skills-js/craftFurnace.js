skill({
  category: "craft",
  description: "Crafts a furnace at a crafting table from 8 cobblestone, mining them first " +
    "when short. Yields 1 furnace, which smelting skills carry and place when they need it.",
  requires: [
    { item: "cobblestone", count: 8, via: "mineCobblestone" },
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
  ],
  yields: [{ item: "furnace" }],
});
async function craftFurnace(bot) {
  return (await gatherRequirements(bot, craftFurnace)) && (await craftItem(bot, "furnace", 1));
}
