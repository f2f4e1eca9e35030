skill({
  category: "collect",
  description: "Collects `count` bamboo within 32 blocks, exploring when none is near: digs " +
    "the second block of each stalk so that the bottom one regrows (a one-block shoot is dug " +
    "when no taller stalk is near) and picks up what falls. Needs nothing; yields bamboo.",
  yields: [{ item: "bamboo" }],
  batch: true,
});
async function collectBamboo(bot, count = 1) {
  const isBamboo = (position) => bot.blockAt(position)?.name === "bamboo";
  const pick = (block) => {
    if (isBamboo(block.position.offset(0, -1, 0))) return null;
    const above = block.position.offset(0, 1, 0);
    return isBamboo(above) ? bot.blockAt(above) : block;
  };
  const rank = (block) => (isBamboo(block.position.offset(0, -1, 0)) ? 0 : 1);
  // A tall stalk drops its pieces over a wide patch.
  return await harvestBlocks(bot, "bamboo", count, ["bamboo"], { pick, rank, radius: 8 });
}
