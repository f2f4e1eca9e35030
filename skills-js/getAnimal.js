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
  const { x: ax, y: ay, z: az } = animal.position.floored();
  try {
    await bot.pathfinder.goto(new GoalNear(ax, ay, az, 2));
  } catch (err) {
    bot.chat(`I cannot get to the ${animal.name}: ${err.message}`);
    return null;
  }
  return bot.entities[animal.id] ?? animal;
}
