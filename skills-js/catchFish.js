skill({
  category: "other",
  description: "Fishes in water within 16 blocks: walks to the shore, casts a fishing rod " +
    "towards open water and waits for a catch, up to 5 casts until a cod comes. Crafts a " +
    "fishing rod first when none is carried. Yields cod (sometimes other fish or junk).",
  requires: [{ item: "fishing_rod", via: "craftFishingRod", keep: true }],
  yields: [{ item: "cod" }],
});
async function catchFish(bot) {
  if (!(await gatherRequirements(bot, catchFish))) return false;
  const WATER = mcData.blocksByName.water.id;
  const isAir = (block) => Boolean(block) && (block.name === "air" || block.name === "cave_air");
  const isWater = (position) => bot.blockAt(position)?.name === "water";
  const surface = bot.findBlocks({ matching: WATER, maxDistance: 16, count: 256 })
    .filter((position) => isAir(bot.blockAt(position.offset(0, 1, 0))));
  if (surface.length === 0) {
    bot.chat("No water nearby, please explore first");
    return false;
  }
  // Open water, so that the bobber lands in it: water on all four sides.
  const SIDES = [[1, 0], [-1, 0], [0, 1], [0, -1]];
  const target = surface.find((p) => SIDES.every(([dx, dz]) => isWater(p.offset(dx, 0, dz)))) ?? surface[0];
  // The shore: a dry cell with solid ground, 2 to 4 blocks from the target, nearest to it first.
  let shore = null;
  for (let dx = -4; dx <= 4; dx++) {
    for (let dz = -4; dz <= 4; dz++) {
      for (const dy of [1, 2, 0]) {
        const cell = target.offset(dx, dy, dz);
        const ground = bot.blockAt(cell.offset(0, -1, 0));
        const distance = Math.hypot(dx, dz);
        if (distance < 2 || !isAir(bot.blockAt(cell)) || !isAir(bot.blockAt(cell.offset(0, 1, 0)))) continue;
        if (!ground || ground.boundingBox !== "block") continue;
        if (!shore || distance < shore.distance) shore = { cell, distance };
      }
    }
  }
  if (shore) {
    await bot.pathfinder.goto(new GoalBlock(shore.cell.x, shore.cell.y, shore.cell.z)).catch(() => {});
  } else {
    await bot.pathfinder.goto(new GoalNear(target.x, target.y + 1, target.z, 4)).catch(() => {});
  }
  await bot.equip(bot.inventory.findInventoryItem("fishing_rod"), "hand");
  const FISH = ["cod", "salmon", "tropical_fish", "pufferfish"];
  const fish = () => FISH.reduce((total, name) => total + bot.inventory.count(name), 0);
  const [codBefore, fishBefore] = [bot.inventory.count("cod"), fish()];
  for (let cast = 0; cast < 5 && bot.inventory.count("cod") <= codBefore; cast++) {
    await bot.lookAt(target.offset(0.5, 1, 0.5));
    // Mineflayer's bot.fish(): casts and resolves once a fish is caught and reeled in.
    let settled = false;
    let failure = null;
    try {
      bot.fish().then(() => { settled = true; }, (err) => { settled = true; failure = err; });
    } catch (err) {
      failure = err;
      settled = true;
    }
    // A bite comes within 5 to 30 s in vanilla; give up on this cast after a minute.
    for (let tick = 0; tick < 1200 && !settled; tick += 10) await bot.waitForTicks(10);
    if (!settled) await bot.activateItem(); // reel the line in
    if (failure) {
      bot.chat(`I could not fish: ${failure.message}`);
      break;
    }
    await bot.waitForTicks(20); // the catch flies to the bot
  }
  const caught = fish() - fishBefore;
  const cod = bot.inventory.count("cod") - codBefore;
  bot.chat(caught > 0 ? `I caught ${caught} fish (${cod} cod)` : "I caught no fish");
  return cod > 0;
}
