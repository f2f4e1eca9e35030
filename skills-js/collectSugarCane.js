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
  return await harvestBlocks(bot, "sugar_cane", count, ["sugar_cane"], { stalk: true, label: "sugar cane" });
}
