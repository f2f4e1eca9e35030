skill({
  category: "smelt",
  description: "Smelts raw iron into iron ingots in a furnace with coal: `count` of them, or " +
    "all the raw iron carried when no count is given. Mines what raw iron and coal are " +
    "missing and crafts a furnace when there is none. Yields iron_ingot.",
  requires: [
    { item: "raw_iron", via: "mineIronOre" },
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "iron_ingot" }],
  batch: true,
});
async function smeltAllRawIron(bot, count = null) {
  const wanted = count ?? Math.max(bot.inventory.count("raw_iron"), 1);
  if (!(await gatherRequirements(bot, smeltAllRawIron, wanted))) return 0;
  return await smeltItem(bot, "raw_iron", "coal", wanted);
}
