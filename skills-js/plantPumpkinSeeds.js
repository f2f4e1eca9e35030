skill({
  category: "plant",
  description: "Plants pumpkin seeds on farmland within 16 blocks, tilling a dirt or grass block " +
    "with a hoe first when there is no free farmland. Collects the seeds and crafts a wooden " +
    "hoe first when missing. Returns true once planted.",
  requires: [
    { item: "pumpkin_seeds", via: "collectPumpkinSeeds" },
    { item: "*_hoe", via: "craftWoodenHoe", keep: true },
  ],
});
async function plantPumpkinSeeds(bot) {
  return (await gatherRequirements(bot, plantPumpkinSeeds)) && (await plantSeeds(bot, "pumpkin_seeds"));
}
