skill({
  category: "collect",
  description: "Collects `count` bamboo within 32 blocks, exploring when none is near: digs " +
    "the second block of each stalk so that the bottom one regrows (a one-block shoot is dug " +
    "when no taller stalk is near) and picks up what falls. Needs nothing; yields bamboo.",
  yields: [{ item: "bamboo" }],
  batch: true,
});
async function collectBamboo(bot, count = 1) {
  // A tall stalk drops its pieces over a wide patch.
  return await harvestBlocks(bot, "bamboo", count, ["bamboo"], { stalk: true, radius: 8 });
}
