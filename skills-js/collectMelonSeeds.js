skill({
  category: "collect",
  description: "Crafts melon seeds from a melon slice, breaking a melon first when there is " +
    "no slice. Yields 1 melon_seeds.",
  requires: [{ item: "melon_slice", via: "collectMelon" }],
  yields: [{ item: "melon_seeds" }],
});
async function collectMelonSeeds(bot) {
  return (await gatherRequirements(bot, collectMelonSeeds)) && (await craftItem(bot, "melon_seeds", 1));
}
