skill({
  category: "collect",
  description: "Breaks short grass within 32 blocks until `count` wheat seeds have dropped " +
    "(about one in eight does), picking them up and exploring when no grass is near. Needs " +
    "nothing; yields wheat_seeds.",
  yields: [{ item: "wheat_seeds" }],
  batch: true,
});
async function collectWheatSeeds(bot, count = 1) {
  return await harvestBlocks(bot, "wheat_seeds", count, ["short_grass"],
    { label: "short grass", maxDigs: 16 * count + 16 });
}
