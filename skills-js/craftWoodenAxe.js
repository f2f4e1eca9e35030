skill({
  category: "craft",
  description: "Crafts a wooden axe at a crafting table from 3 planks and 2 sticks, crafting " +
    "whatever is missing first. Yields 1 wooden_axe.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "stick", count: 2, via: "craftSticks" },
    { item: "*_planks", count: 3, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "wooden_axe" }],
});
async function craftWoodenAxe(bot) {
  return (await gatherRequirements(bot, craftWoodenAxe)) && (await craftItem(bot, "wooden_axe", 1));
}
