skill({
  category: "mine",
  description: "Mines five coal ores (deepslate coal ore counts) with a pickaxe, exploring " +
    "down when none is near; crafts a wooden pickaxe first when there is none. Yields 5 coal.",
  requires: [{ item: ["wooden_pickaxe", "stone_pickaxe", "copper_pickaxe", "iron_pickaxe", "golden_pickaxe", "diamond_pickaxe", "netherite_pickaxe"], via: "craftWoodenPickaxe", keep: true }],
  yields: [{ item: "coal", count: 5 }],
});
async function mineFiveCoalOres(bot) {
  if (!(await gatherRequirements(bot, mineFiveCoalOres))) return 0;
  return await exploreAndMine(bot, ["coal_ore", "deepslate_coal_ore"], 5, 40);
}
