skill({
  category: "collect",
  description: "Digs `count` dirt or grass blocks (grass drops dirt) within 32 blocks, " +
    "nearest first, with a shovel when carried, exploring when none is near. Needs nothing; " +
    "yields dirt.",
  yields: [{ item: "dirt" }],
  batch: true,
});
async function collectDirt(bot, count = 1) {
  return await exploreAndMine(bot, ["dirt", "grass_block"], count);
}
