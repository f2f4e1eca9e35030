skill({
  category: "craft",
  description: "Crafts a block of amethyst from 4 amethyst shards, mining whatever is missing " +
    "first. Yields 1 amethyst_block.",
  requires: [
    { item: "amethyst_shard", count: 4, via: "mineAmethystCluster" },
  ],
  yields: [{ item: "amethyst_block" }],
});
async function craftAmethystBlock(bot) {
  return (await gatherRequirements(bot, craftAmethystBlock)) && (await craftItem(bot, "amethyst_block", 1));
}
