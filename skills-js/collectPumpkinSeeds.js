skill({
  category: "collect",
  description: "Crafts 4 pumpkin seeds from a pumpkin, breaking a pumpkin first when there " +
    "is none. Yields 4 pumpkin_seeds.",
  requires: [{ item: "pumpkin", via: "collectPumpkin" }],
  yields: [{ item: "pumpkin_seeds", count: 4 }],
});
async function collectPumpkinSeeds(bot) {
  return (await gatherRequirements(bot, collectPumpkinSeeds)) && (await craftItem(bot, "pumpkin_seeds", 4));
}
