skill({
  category: "craft",
  description: "Crafts a jukebox at a crafting table from 8 planks and 1 diamond, mining and " +
    "crafting whatever is missing first. Yields 1 jukebox.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "diamond", count: 1, via: "mineDiamond" },
    { item: "*_planks", count: 8, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "jukebox" }],
});
async function craftJukebox(bot) {
  return (await gatherRequirements(bot, craftJukebox)) && (await craftItem(bot, "jukebox", 1));
}
