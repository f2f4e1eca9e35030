skill({
  category: "smelt",
  description: "Smelts raw copper into copper ingots in a furnace with coal: `count` of them, " +
    "or all the raw copper carried when no count is given. Mines what raw copper and coal " +
    "are missing and crafts a furnace when there is none. Yields copper_ingot.",
  requires: [
    { item: "raw_copper", via: "mineCopperOre" },
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "copper_ingot" }],
  batch: true,
});
async function smeltAllRawCopper(bot, count = null) {
  const wanted = count ?? Math.max(bot.inventory.count("raw_copper"), 1);
  if (!(await gatherRequirements(bot, smeltAllRawCopper, wanted))) return 0;
  return await smeltItem(bot, "raw_copper", "coal", wanted);
}
