skill({
  category: "craft",
  description: "Crafts shears from 2 iron ingots, smelting and mining whatever is missing first. " +
    "Yields 1 shears.",
  requires: [
    { item: "iron_ingot", count: 2, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "shears" }],
});
async function craftShears(bot) {
  return (await gatherRequirements(bot, craftShears)) && (await craftItem(bot, "shears", 1));
}
