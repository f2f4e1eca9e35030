skill({
  category: "plant",
  description: "Plants melon seeds on farmland within 16 blocks, tilling a dirt or grass block " +
    "with a hoe first when there is no free farmland. Collects the seeds and crafts a wooden " +
    "hoe first when missing. Returns true once planted.",
  requires: [
    { item: "melon_seeds", via: "collectMelonSeeds" },
    { item: "*_hoe", via: "craftWoodenHoe", keep: true },
  ],
});
async function plantMelonSeeds(bot) {
  return (await gatherRequirements(bot, plantMelonSeeds)) && (await plantSeeds(bot, "melon_seeds"));
}
