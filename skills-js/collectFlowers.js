skill({
  category: "collect",
  description: "Picks one small flower within 32 blocks (dandelion, poppy, cornflower, " +
    "tulips, orchid, allium, bluet, daisy, lily of the valley, torchflower, eyeblossom), " +
    "exploring when none is near. Needs nothing; yields that flower.",
});
async function collectFlowers(bot) {
  const FLOWERS = ["dandelion", "poppy", "blue_orchid", "allium", "azure_bluet", "red_tulip",
    "orange_tulip", "white_tulip", "pink_tulip", "oxeye_daisy", "cornflower", "lily_of_the_valley",
    "torchflower", "open_eyeblossom", "closed_eyeblossom"];
  return await harvestBlocks(bot, FLOWERS, 1, FLOWERS, { itemLabel: "flower", label: "flowers" });
}
