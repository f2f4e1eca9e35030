skill({
  category: "collect",
  description: "Collects `count` cactus within 32 blocks, exploring when none is near: digs " +
    "the second block of each cactus so that the bottom one regrows (a one-block cactus is " +
    "dug when no taller one is near) and picks up the pieces. Needs nothing; yields cactus.",
  yields: [{ item: "cactus" }],
  batch: true,
});
async function collectCactusBlocks(bot, count = 1) {
  const isCactus = (position) => bot.blockAt(position)?.name === "cactus";
  const pick = (block) => {
    if (isCactus(block.position.offset(0, -1, 0))) return null;
    const above = block.position.offset(0, 1, 0);
    return isCactus(above) ? bot.blockAt(above) : block;
  };
  const rank = (block) => (isCactus(block.position.offset(0, -1, 0)) ? 0 : 1);
  return await harvestBlocks(bot, "cactus", count, ["cactus"], { pick, rank });
}
