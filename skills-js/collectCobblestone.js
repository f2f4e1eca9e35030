skill({
  category: "collect",
  description: "Mines `count` stone (10 when no count is given; cobblestone blocks count " +
    "too) with a pickaxe, digging down to it, for cobblestone; crafts a wooden pickaxe first " +
    "when there is none. Yields cobblestone.",
  requires: [{ item: ["wooden_pickaxe", "stone_pickaxe", "copper_pickaxe", "iron_pickaxe", "golden_pickaxe", "diamond_pickaxe", "netherite_pickaxe"], via: "craftWoodenPickaxe", keep: true }],
  yields: [{ item: "cobblestone" }],
  batch: true,
});
async function collectCobblestone(bot, count = 10) {
  if (!(await gatherRequirements(bot, collectCobblestone, count))) return 0;
  return await exploreAndMine(bot, ["stone", "cobblestone"], count, -64);
}
