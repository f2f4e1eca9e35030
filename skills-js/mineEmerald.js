skill({
  category: "mine",
  description: "Mines one emerald ore (deepslate emerald ore counts) with an iron pickaxe or " +
    "better, digging down to the deep layers (below y 16) to look for it; crafts an iron " +
    "pickaxe first when there is none. Yields an emerald.",
  requires: [{ item: ["iron_pickaxe", "diamond_pickaxe", "netherite_pickaxe"], via: "craftIronPickaxe", keep: true }],
  yields: [{ item: "emerald" }],
});
async function mineEmerald(bot) {
  if (!(await gatherRequirements(bot, mineEmerald))) return 0;
  return await exploreAndMine(bot, ["emerald_ore", "deepslate_emerald_ore"], 1, 16);
}
