skill({
  category: "craft",
  description: "Crafts a wooden sword at a crafting table from 2 planks and 1 stick, crafting " +
    "whatever is missing first. Yields 1 wooden_sword.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "stick", count: 1, via: "craftSticks" },
    { item: "*_planks", count: 2, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "wooden_sword" }],
});
async function craftWoodenSword(bot) {
  return (await gatherRequirements(bot, craftWoodenSword)) && (await craftItem(bot, "wooden_sword", 1));
}
