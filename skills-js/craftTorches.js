skill({
  category: "craft",
  description: "Crafts 4 torches from 1 coal (or charcoal) and 1 stick, mining and crafting " +
    "whatever is missing first. Yields 4 torch.",
  requires: [
    { item: ["coal", "charcoal"], count: 1, via: "mineCoalOre" },
    { item: "stick", count: 1, via: "craftSticks" },
  ],
  yields: [{ item: "torch", count: 4 }],
});
async function craftTorches(bot) {
  return (await gatherRequirements(bot, craftTorches)) && (await craftItem(bot, "torch", 4));
}
