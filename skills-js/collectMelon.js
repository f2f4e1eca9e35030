skill({
  category: "collect",
  description: "Breaks one melon block within 32 blocks (with an axe when carried), " +
    "exploring when none is near, and picks up the slices (3 to 7). Needs nothing; yields " +
    "at least 3 melon_slice.",
  yields: [{ item: "melon_slice", count: 3 }],
});
async function collectMelon(bot) {
  return await harvestBlocks(bot, "melon_slice", 3, ["melon"], { label: "melon", maxDigs: 3 });
}
