skill({
  category: "collect",
  description: "Digs `count` sand blocks within 32 blocks, nearest first, with a shovel when " +
    "carried, exploring when none is near. Needs nothing; yields sand.",
  yields: [{ item: "sand" }],
  batch: true,
});
async function collectSand(bot, count = 1) {
  return await exploreAndMine(bot, ["sand"], count);
}
