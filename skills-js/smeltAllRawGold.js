skill({
  category: "smelt",
  description: "Smelts raw gold into gold ingots in a furnace with coal: `count` of them, or " +
    "all the raw gold carried when no count is given. Mines what raw gold (with an iron " +
    "pickaxe) and coal are missing and crafts a furnace when there is none. Yields gold_ingot.",
  requires: [
    { item: "raw_gold", via: "mineGoldOre" },
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "gold_ingot" }],
  batch: true,
});
async function smeltAllRawGold(bot, count = null) {
  const wanted = count ?? Math.max(bot.inventory.count("raw_gold"), 1);
  if (!(await gatherRequirements(bot, smeltAllRawGold, wanted))) return 0;
  return await smeltItem(bot, "raw_gold", "coal", wanted);
}
