skill({
  category: "collect",
  description: "Collects `count` cactus within 32 blocks, exploring when none is near: digs " +
    "the second block of each cactus so that the bottom one regrows (a one-block cactus is " +
    "dug when no taller one is near) and picks up the pieces. Needs nothing; yields cactus.",
  yields: [{ item: "cactus" }],
  batch: true,
});
async function collectCactusBlocks(bot, count = 1) {
  return await harvestBlocks(bot, "cactus", count, ["cactus"], { stalk: true });
}
