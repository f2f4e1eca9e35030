skill({
  category: "craft",
  description: "Crafts 4 wooden bowls at a crafting table from 3 planks, crafting whatever is " +
    "missing first. Yields 4 bowl.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "*_planks", count: 3, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "bowl", count: 4 }],
});
async function craftBowl(bot) {
  return (await gatherRequirements(bot, craftBowl)) && (await craftItem(bot, "bowl", 4));
}
