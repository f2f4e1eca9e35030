skill({
  category: "primitive",
  description: "Finds the nearest farm animal (cow, pig, sheep, chicken, rabbit, goat, " +
    "mooshroom, horse, donkey, llama), or the nearest of `type`, within 32 blocks of (x, y, z) " +
    "(or of the bot), walks next to it and returns the entity. Returns null after chatting " +
    "\"No X nearby, please explore first\" or why it cannot reach it.",
});
async function getAnimal(bot, type = null, x, y, z) {
  const FARM = ["cow", "pig", "sheep", "chicken", "rabbit", "goat", "mooshroom", "horse", "donkey", "llama"];
  let centre = bot.entity.position;
  if (x !== undefined && x !== null) centre = typeof x === "object" ? new Vec3(x.x, x.y, x.z) : new Vec3(x, y, z);
  const wanted = (entity) => (type === null ? FARM.includes(entity.name) : entity.name === type);
  const animal = Object.values(bot.entities)
    .filter((entity) => wanted(entity) && entity.position.distanceTo(centre) <= 32)
    .sort((a, b) => a.position.distanceTo(centre) - b.position.distanceTo(centre))[0];
  if (!animal) {
    bot.chat(`No ${type ?? "farm animal"} nearby, please explore first`);
    return null;
  }
  // A second try a moment later, a little less close: the world around may still be loading.
  for (const [radius, wait] of [[2, 0], [3, 20]]) {
    await bot.waitForTicks(wait);
    const { x: ax, y: ay, z: az } = (bot.entities[animal.id] ?? animal).position.floored();
    try {
      await bot.pathfinder.goto(new GoalNear(ax, ay, az, radius));
      return bot.entities[animal.id] ?? animal;
    } catch (err) {
      if (radius === 3) bot.chat(`I cannot get to the ${animal.name}: ${err.message}`);
    }
  }
  return null;
}
