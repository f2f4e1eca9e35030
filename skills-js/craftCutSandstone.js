skill({
  category: "craft",
  description: "Crafts 4 cut sandstone from 4 sandstone, collecting whatever is missing first. " +
    "Yields 4 cut_sandstone.",
  requires: [
    { item: "sandstone", count: 4, via: "collectSandstone" },
  ],
  yields: [{ item: "cut_sandstone", count: 4 }],
});
async function craftCutSandstone(bot) {
  return (await gatherRequirements(bot, craftCutSandstone)) && (await craftItem(bot, "cut_sandstone", 4));
}
