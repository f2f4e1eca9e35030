skill({
  category: "craft",
  description: "Crafts 6 cobblestone walls at a crafting table from 6 cobblestone, mining and " +
    "crafting whatever is missing first. Yields 6 cobblestone_wall.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "cobblestone", count: 6, via: "mineCobblestone" },
  ],
  yields: [{ item: "cobblestone_wall", count: 6 }],
});
async function craftCobblestoneWall(bot) {
  return (await gatherRequirements(bot, craftCobblestoneWall)) && (await craftItem(bot, "cobblestone_wall", 6));
}
