skill({
  category: "collect",
  description: "Collects `count` sugar cane within 32 blocks, exploring when none is near: " +
    "digs the second block of each stalk so that the bottom one regrows (a stalk one block " +
    "high is dug whole when no taller one is near) and picks up the canes. Needs nothing; " +
    "yields sugar_cane.",
  yields: [{ item: "sugar_cane" }],
  batch: true,
});
async function collectSugarCane(bot, count = 1) {
  const isCane = (position) => bot.blockAt(position)?.name === "sugar_cane";
  // Only the bottom block of a stalk is a candidate; dig the one above it when there is one.
  const pick = (block) => {
    if (isCane(block.position.offset(0, -1, 0))) return null;
    const above = block.position.offset(0, 1, 0);
    return isCane(above) ? bot.blockAt(above) : block;
  };
  const rank = (block) => (isCane(block.position.offset(0, -1, 0)) ? 0 : 1);
  return await harvestBlocks(bot, "sugar_cane", count, ["sugar_cane"], { pick, rank, label: "sugar cane" });
}
