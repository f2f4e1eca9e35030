skill({
  category: "collect",
  description: "Harvests `count` ripe wheat crops (age 7) within 32 blocks with bot.dig, " +
    "exploring when none is near, and picks up the wheat and seeds they drop. Needs nothing; " +
    "yields 1 wheat per crop.",
  yields: [{ item: "wheat" }],
  batch: true,
});
async function collectWheat(bot, count = 1) {
  const ripe = (block) => block.name === "wheat" && block.getProperties().age === 7;
  return await harvestBlocks(bot, "wheat", count, ripe, { label: "ripe wheat" });
}
