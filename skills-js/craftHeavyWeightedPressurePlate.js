skill({
  category: "craft",
  description: "Crafts a heavy weighted pressure plate from 2 iron ingots, smelting and mining " +
    "whatever is missing first. Yields 1 heavy_weighted_pressure_plate.",
  requires: [
    { item: "iron_ingot", count: 2, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "heavy_weighted_pressure_plate" }],
});
async function craftHeavyWeightedPressurePlate(bot) {
  return (await gatherRequirements(bot, craftHeavyWeightedPressurePlate)) && (await craftItem(bot, "heavy_weighted_pressure_plate", 1));
}
