skill({
  category: "smelt",
  description: "Smelts `count` sand into glass in a furnace with coal, digging what sand and " +
    "mining what coal are missing and crafting a furnace when there is none. Yields glass.",
  requires: [
    { item: "sand", via: "collectSand" },
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "glass" }],
  batch: true,
});
async function smeltSandIntoGlass(bot, count = 1) {
  if (!(await gatherRequirements(bot, smeltSandIntoGlass, count))) return 0;
  return await smeltItem(bot, "sand", "coal", count);
}
