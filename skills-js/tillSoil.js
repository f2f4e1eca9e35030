skill({
  category: "primitive",
  description: "Tills a dirt or grass block with air above into farmland with the hoe carried: " +
    "one within `range` blocks, not the one the bot stands on when another will do. Returns " +
    "the farmland block, or null after chatting why (no hoe, no soil, no path, refused).",
});
async function tillSoil(bot, range = 32) {
  if (countItems(bot, "*_hoe") === 0) {
    bot.chat("I cannot make farmland because I need: a hoe");
    return null;
  }
  const SOILS = ["grass_block", "dirt", "dirt_path"].map((name) => mcData.blocksByName[name].id);
  const isAir = (block) => Boolean(block) && (block.name === "air" || block.name === "cave_air");
  const underFeet = bot.entity.position.floored().offset(0, -1, 0);
  // Most soil lies buried: ask for enough blocks to reach the open ones.
  const soils = bot.findBlocks({ matching: SOILS, maxDistance: range, count: 512 })
    .map((position) => bot.blockAt(position))
    .filter((block) => block && isAir(bot.blockAt(block.position.offset(0, 1, 0))));
  const soil = soils.find((block) => !block.position.equals(underFeet)) ?? soils[0];
  if (!soil) {
    bot.chat("No dirt or grass_block nearby, please explore first");
    return null;
  }
  const { x, y, z } = soil.position;
  if (bot.entity.position.distanceTo(soil.position.offset(0.5, 0.5, 0.5)) > 4) {
    try {
      await bot.pathfinder.goto(new GoalGetToBlock(x, y, z));
    } catch (err) {
      bot.chat(`I cannot get to the ${soil.name} at ${x},${y},${z}: ${err.message}`);
      return null;
    }
  }
  if (!(await equipHoe(bot))) return null;
  await bot.lookAt(soil.position.offset(0.5, 1, 0.5));
  await bot.activateBlock(bot.blockAt(soil.position));
  for (let tick = 0; tick < 20 && bot.blockAt(soil.position)?.name !== "farmland"; tick++) await bot.waitForTicks(1);
  if (bot.blockAt(soil.position)?.name !== "farmland") {
    bot.chat(`I could not till the ${soil.name} at ${x},${y},${z} into farmland`);
    return null;
  }
  bot.chat(`I made farmland at ${x},${y},${z}`);
  return bot.blockAt(soil.position);
}
