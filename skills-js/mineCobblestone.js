skill({
  category: "mine",
  description: "Mines `count` stone with a pickaxe, digging down to it, for cobblestone; " +
    "crafts a wooden pickaxe first when there is none. Yields cobblestone.",
  requires: [{ item: ["wooden_pickaxe", "stone_pickaxe", "iron_pickaxe", "golden_pickaxe", "diamond_pickaxe", "netherite_pickaxe"], via: "craftWoodenPickaxe", keep: true }],
  yields: [{ item: "cobblestone" }],
  batch: true,
});
async function mineCobblestone(bot, count = 1) {
  if (!(await gatherRequirements(bot, mineCobblestone, count))) return 0;
  return await exploreAndMine(bot, ["stone", "cobblestone"], count, -64);
}
