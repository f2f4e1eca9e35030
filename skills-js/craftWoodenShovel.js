skill({
  category: "craft",
  description: "Crafts a wooden shovel at a crafting table from 1 plank and 2 sticks, crafting " +
    "whatever is missing first. Yields 1 wooden_shovel.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "stick", count: 2, via: "craftSticks" },
    { item: "*_planks", count: 1, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "wooden_shovel" }],
});
async function craftWoodenShovel(bot) {
  return (await gatherRequirements(bot, craftWoodenShovel)) && (await craftItem(bot, "wooden_shovel", 1));
}
