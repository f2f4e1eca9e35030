skill({
  category: "primitive",
  description: "Plants one seed (wheat_seeds, beetroot_seeds, melon_seeds, pumpkin_seeds, " +
    "carrot or potato; `type` or any carried) on free farmland within 16 blocks, tilling a " +
    "dirt or grass block with a hoe first when there is none. Chats \"I planted X\" and returns " +
    "true; false, saying why (no seeds, no hoe, nowhere to plant), otherwise.",
});
async function plantSeeds(bot, type = null) {
  const SEEDS = ["wheat_seeds", "beetroot_seeds", "melon_seeds", "pumpkin_seeds", "carrot", "potato",
    "torchflower_seeds", "pitcher_pod"];
  // A crop's name also names its seed.
  const BY_CROP = { wheat: "wheat_seeds", beetroot: "beetroot_seeds", beetroots: "beetroot_seeds", melon: "melon_seeds",
    pumpkin: "pumpkin_seeds", carrots: "carrot", potatoes: "potato", torchflower: "torchflower_seeds" };
  let seed = type === null ? null : BY_CROP[type] ?? type;
  if (seed !== null && !SEEDS.includes(seed)) {
    bot.chat(`I cannot plant ${type}: it is no seed (${SEEDS.join(", ")})`);
    return false;
  }
  if (seed === null) seed = SEEDS.find((name) => bot.inventory.count(name) > 0) ?? null;
  if (seed === null || bot.inventory.count(seed) === 0) {
    const wanted = seed ?? "wheat_seeds";
    bot.chat(`I cannot plant ${wanted} because I need: 1 more ${wanted}`);
    return false;
  }
  const isAir = (block) => Boolean(block) && (block.name === "air" || block.name === "cave_air");
  const freeOnTop = (names) => bot.findBlocks({ matching: names.map((name) => mcData.blocksByName[name].id), maxDistance: 16, count: 64 })
    .map((position) => bot.blockAt(position))
    .filter((block) => block && isAir(bot.blockAt(block.position.offset(0, 1, 0))));

  const farmland = freeOnTop(["farmland"])[0] ?? (await tillSoil(bot));
  if (!farmland) return false;
  const { x, y, z } = farmland.position;
  try {
    await bot.pathfinder.goto(new GoalGetToBlock(x, y, z));
    await bot.equip(seed, "hand");
    await bot.placeBlock(farmland, new Vec3(0, 1, 0));
  } catch (err) {
    bot.chat(`I could not plant ${seed} at ${x},${y + 1},${z}: ${err.message}`);
    return false;
  }
  if (isAir(bot.blockAt(farmland.position.offset(0, 1, 0)))) {
    bot.chat(`I could not plant ${seed} at ${x},${y + 1},${z}`);
    return false;
  }
  bot.chat(`I planted ${seed}`);
  return true;
}
