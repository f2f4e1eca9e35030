skill({
  category: "place",
  description: "Pours a water bucket onto free ground next to the bot, filling the bucket at " +
    "a water source first when no water bucket is carried. Leaves an empty bucket; returns " +
    "true once water is there.",
  requires: [{ item: "water_bucket", via: "collectWaterWithBucket" }],
});
async function placeWater(bot) {
  if (!(await gatherRequirements(bot, placeWater))) return false;
  // findSuitablePosition also offers water cells; pouring needs a dry one.
  let cell = await findSuitablePosition(bot);
  if (cell && bot.blockAt(cell)?.name === "water") {
    const feet = bot.entity.position.floored();
    cell = null;
    for (let dx = -2; dx <= 2 && !cell; dx++) {
      for (let dz = -2; dz <= 2 && !cell; dz++) {
        for (const dy of [0, -1, 1]) {
          const at = feet.offset(dx, dy, dz);
          const below = bot.blockAt(at.offset(0, -1, 0));
          if ((dx !== 0 || dz !== 0) && ["air", "cave_air"].includes(bot.blockAt(at)?.name) &&
            below && below.boundingBox === "block") {
            cell = at;
            break;
          }
        }
      }
    }
  }
  if (!cell) {
    bot.chat("I cannot place water: there is no free spot nearby");
    return false;
  }
  const hasWater = () => bot.blockAt(cell)?.name === "water";
  const ground = bot.blockAt(cell.offset(0, -1, 0));
  await bot.equip(bot.inventory.findInventoryItem("water_bucket"), "hand");
  // Aim at the top face of the ground under the free cell.
  await bot.lookAt(cell.offset(0.5, 0, 0.5));
  await bot.activateItem();
  for (let tick = 0; tick < 10 && !hasWater(); tick++) await bot.waitForTicks(1);
  if (!hasWater() && bot.inventory.count("water_bucket") > 0) {
    // Servers that pour on a click at the block rather than on using the item.
    await bot.activateBlock(ground);
    for (let tick = 0; tick < 10 && !hasWater(); tick++) await bot.waitForTicks(1);
  }
  if (!hasWater()) {
    bot.chat("I could not pour the water");
    return false;
  }
  bot.chat("I placed water");
  return true;
}
