skill({
  category: "collect",
  description: "Gets `count` sandstone: mines sandstone blocks within 32 with a pickaxe " +
    "(crafting a wooden one when there is none), and crafts the rest from 4 sand each, " +
    "digging the sand first. Yields sandstone.",
  requires: [{ item: ["wooden_pickaxe", "stone_pickaxe", "copper_pickaxe", "iron_pickaxe", "golden_pickaxe", "diamond_pickaxe", "netherite_pickaxe"], via: "craftWoodenPickaxe", keep: true }],
  yields: [{ item: "sandstone" }],
  batch: true,
});
async function collectSandstone(bot, count = 1) {
  if (!(await gatherRequirements(bot, collectSandstone, count))) return 0;
  const start = bot.inventory.count("sandstone");
  const got = () => bot.inventory.count("sandstone") - start;
  if (bot.findBlock({ matching: mcData.blocksByName.sandstone.id, maxDistance: 32 })) {
    await mineBlock(bot, "sandstone", count);
  }
  const missing = count - got();
  if (missing > 0) {
    const sandShort = 4 * missing - bot.inventory.count("sand");
    if (sandShort > 0) await exploreAndMine(bot, ["sand"], sandShort);
    const crafts = Math.min(missing, Math.floor(bot.inventory.count("sand") / 4));
    if (crafts > 0) await craftItem(bot, "sandstone", crafts);
  }
  if (got() < count) bot.chat(`I could only collect ${got()} of ${count} sandstone`);
  else bot.chat(`I collected ${got()} sandstone`);
  return got();
}
