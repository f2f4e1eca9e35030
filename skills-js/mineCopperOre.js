skill({
  category: "mine",
  description: "Mines `count` copper ore (deepslate copper ore counts) with a stone pickaxe " +
    "or better, digging down to y 32 and looking around there when none is near; crafts a " +
    "stone pickaxe first when there is none. Each ore yields at least 2 raw_copper.",
  requires: [{ item: ["stone_pickaxe", "copper_pickaxe", "iron_pickaxe", "diamond_pickaxe", "netherite_pickaxe"], via: "craftStonePickaxe", keep: true }],
  yields: [{ item: "raw_copper", count: 2 }],
  batch: true,
});
async function mineCopperOre(bot, count = 1) {
  if (!(await gatherRequirements(bot, mineCopperOre, count))) return 0;
  return await exploreAndMine(bot, ["copper_ore", "deepslate_copper_ore"], count, 32);
}
