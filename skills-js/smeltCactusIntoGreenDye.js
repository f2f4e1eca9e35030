skill({
  category: "smelt",
  description: "Smelts `count` cactus into green dye in a furnace with coal, collecting what " +
    "cactus and mining what coal are missing and crafting a furnace when there is none. " +
    "Yields green_dye.",
  requires: [
    { item: "cactus", via: "collectCactusBlocks" },
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "green_dye" }],
  batch: true,
});
async function smeltCactusIntoGreenDye(bot, count = 1) {
  if (!(await gatherRequirements(bot, smeltCactusIntoGreenDye, count))) return 0;
  return await smeltItem(bot, "cactus", "coal", count);
}
