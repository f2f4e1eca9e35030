skill({
  category: "craft",
  description: "Crafts a white bed at a crafting table from 3 white wool and 3 planks, hunting " +
    "and crafting whatever is missing first. Yields 1 white_bed.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "white_wool", count: 3, via: "killOneSheep" },
    { item: "*_planks", count: 3, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "white_bed" }],
});
async function craftWhiteBed(bot) {
  return (await gatherRequirements(bot, craftWhiteBed)) && (await craftItem(bot, "white_bed", 1));
}
