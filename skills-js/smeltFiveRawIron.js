skill({
  category: "smelt",
  description: "Smelts 5 raw iron into 5 iron ingots in a furnace with 1 coal, mining what " +
    "raw iron and coal are missing and crafting a furnace when there is none. Yields 5 " +
    "iron_ingot.",
  requires: [
    { item: "raw_iron", count: 5, via: "mineIronOre" },
    { item: "coal", via: "mineCoalOre" },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "iron_ingot", count: 5 }],
});
async function smeltFiveRawIron(bot) {
  return (await gatherRequirements(bot, smeltFiveRawIron)) && (await smeltItem(bot, "raw_iron", "coal", 5)) === 5;
}
