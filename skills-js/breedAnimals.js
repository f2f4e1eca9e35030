skill({
  category: "primitive",
  description: "Breeds two animals of `type` standing within 8 blocks of each other (exploring " +
    "when no such pair is near): walks to them, feeds each its breeding food (which must be " +
    "carried; see feedAnimals) and waits up to 10 s for a baby to appear. Chats the outcome; " +
    "returns whether a baby appeared.",
});
async function breedAnimals(bot, type) {
  const plural = type === "sheep" ? "sheep" : `${type}s`;
  const others = (entity) => Object.values(bot.entities).filter((other) => other.id !== entity.id &&
    other.name === type && other.position.distanceTo(entity.position) <= 8);
  const first = await findEntityOrExplore(bot, type, (entity) => others(entity).length > 0);
  if (!first) return false;
  if (!(await getAnimal(bot, type, first.position))) return false;
  const known = new Set(Object.keys(bot.entities).map(Number));
  let born = null;
  const onSpawn = (entity) => {
    if (entity.name === type && !known.has(entity.id) && entity.position.distanceTo(bot.entity.position) <= 16) born = entity;
  };
  bot.on("entitySpawn", onSpawn);
  try {
    if ((await feedAnimals(bot, 1, type)) < 2) return false;
    for (let tick = 0; tick < 200 && !born; tick += 5) await bot.waitForTicks(5);
  } finally {
    bot.removeListener("entitySpawn", onSpawn);
  }
  bot.chat(born ? `I bred two ${plural}: a baby ${type} appeared` : `I fed two ${plural} but no baby appeared`);
  return Boolean(born);
}
