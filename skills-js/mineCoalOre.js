skill({
  category: "mine",
  description: "Mines `count` coal ore (deepslate coal ore counts) with a pickaxe, exploring " +
    "down when none is near; crafts a wooden pickaxe first when there is none. Yields coal.",
  requires: [{ item: ["wooden_pickaxe", "stone_pickaxe", "iron_pickaxe", "golden_pickaxe", "diamond_pickaxe", "netherite_pickaxe"], via: "craftWoodenPickaxe", keep: true }],
  yields: [{ item: "coal" }],
  batch: true,
});
async function mineCoalOre(bot, count = 1) {
  if (!(await gatherRequirements(bot, mineCoalOre, count))) return 0;
  return await exploreAndMine(bot, ["coal_ore", "deepslate_coal_ore"], count, 40);
}
