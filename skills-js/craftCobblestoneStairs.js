skill({
  category: "craft",
  description: "Crafts 4 cobblestone stairs at a crafting table from 6 cobblestone, mining and " +
    "crafting whatever is missing first. Yields 4 cobblestone_stairs.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "cobblestone", count: 6, via: "mineCobblestone" },
  ],
  yields: [{ item: "cobblestone_stairs", count: 4 }],
});
async function craftCobblestoneStairs(bot) {
  return (await gatherRequirements(bot, craftCobblestoneStairs)) && (await craftItem(bot, "cobblestone_stairs", 4));
}
