skill({
  category: "craft",
  description: "Crafts a wooden pickaxe at a crafting table from 3 planks and 2 sticks, " +
    "making whatever is missing first. Yields 1 wooden_pickaxe.",
  requires: [
    { item: "*_planks", count: 3, via: "craftWoodenPlanks" },
    { item: "stick", count: 2, via: "craftSticks" },
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
  ],
  yields: [{ item: "wooden_pickaxe" }],
});
async function craftWoodenPickaxe(bot) {
  return (await gatherRequirements(bot, craftWoodenPickaxe)) && (await craftItem(bot, "wooden_pickaxe", 1));
}
