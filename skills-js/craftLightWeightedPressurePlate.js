skill({
  category: "craft",
  description: "Crafts a light weighted pressure plate from 2 gold ingots, smelting and mining " +
    "whatever is missing first. Yields 1 light_weighted_pressure_plate.",
  requires: [
    { item: "gold_ingot", count: 2, via: "smeltAllRawGold" },
  ],
  yields: [{ item: "light_weighted_pressure_plate" }],
});
async function craftLightWeightedPressurePlate(bot) {
  return (await gatherRequirements(bot, craftLightWeightedPressurePlate)) && (await craftItem(bot, "light_weighted_pressure_plate", 1));
}
