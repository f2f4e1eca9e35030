skill({
  category: "craft",
  description: "Crafts sticks from planks, four per two planks, making planks first when " +
    "short. Yields 4 sticks per run.",
  requires: [{ item: "*_planks", count: 2, via: "craftWoodenPlanks" }],
  yields: [{ item: "stick", count: 4 }],
  batch: true,
});
async function craftSticks(bot, count = 1) {
  return (await gatherRequirements(bot, craftSticks, count)) && (await craftItem(bot, "stick", 4 * count));
}
