skill({
  category: "plant",
  description: "Plants wheat seeds on farmland within 16 blocks, tilling a dirt or grass block " +
    "with a hoe first when there is no free farmland. Collects the seeds and crafts a wooden " +
    "hoe first when missing. Returns true once planted.",
  requires: [
    { item: "wheat_seeds", via: "collectWheatSeeds" },
    { item: "*_hoe", via: "craftWoodenHoe", keep: true },
  ],
});
async function plantWheatSeeds(bot) {
  return (await gatherRequirements(bot, plantWheatSeeds)) && (await plantSeeds(bot, "wheat_seeds"));
}
