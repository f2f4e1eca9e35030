skill({
  category: "mine",
  description: "Mines `count` redstone ore (deepslate redstone ore counts) with an iron " +
    "pickaxe or better, digging down to the deep layers (below y 16) to look for it; crafts " +
    "an iron pickaxe first when there is none. Each ore yields at least 4 redstone.",
  requires: [{ item: ["iron_pickaxe", "diamond_pickaxe", "netherite_pickaxe"], via: "craftIronPickaxe", keep: true }],
  yields: [{ item: "redstone", count: 4 }],
  batch: true,
});
async function mineRedstoneOre(bot, count = 1) {
  if (!(await gatherRequirements(bot, mineRedstoneOre, count))) return 0;
  return await exploreAndMine(bot, ["redstone_ore", "deepslate_redstone_ore"], count, 16);
}
