skill({
  category: "craft",
  description: "Crafts a redstone torch from 1 redstone dust and 1 stick, mining and crafting " +
    "whatever is missing first. Yields 1 redstone_torch.",
  requires: [
    { item: "redstone", count: 1, via: "mineRedstoneOre" },
    { item: "stick", count: 1, via: "craftSticks" },
  ],
  yields: [{ item: "redstone_torch" }],
});
async function craftRedstoneTorch(bot) {
  return (await gatherRequirements(bot, craftRedstoneTorch)) && (await craftItem(bot, "redstone_torch", 1));
}
