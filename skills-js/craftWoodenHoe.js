skill({
  category: "craft",
  description: "Crafts a wooden hoe at a crafting table from 2 planks and 2 sticks, crafting " +
    "whatever is missing first. Yields 1 wooden_hoe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "stick", count: 2, via: "craftSticks" },
    { item: "*_planks", count: 2, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "wooden_hoe" }],
});
async function craftWoodenHoe(bot) {
  return (await gatherRequirements(bot, craftWoodenHoe)) && (await craftItem(bot, "wooden_hoe", 1));
}
