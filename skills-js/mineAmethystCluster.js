skill({
  category: "mine",
  description: "Mines one fully grown amethyst cluster in a geode with a pickaxe, digging " +
    "down below y 30 to look for one; crafts a wooden pickaxe first when there is none. " +
    "Yields at least 2 amethyst_shard (4 with a pickaxe in vanilla).",
  requires: [{ item: ["wooden_pickaxe", "stone_pickaxe", "copper_pickaxe", "iron_pickaxe", "golden_pickaxe", "diamond_pickaxe", "netherite_pickaxe"], via: "craftWoodenPickaxe", keep: true }],
  yields: [{ item: "amethyst_shard", count: 2 }],
});
async function mineAmethystCluster(bot) {
  if (!(await gatherRequirements(bot, mineAmethystCluster))) return 0;
  return await exploreAndMine(bot, ["amethyst_cluster"], 1, 30);
}
