skill({
  category: "breed",
  description: "Breeds two sheep standing within 8 blocks of each other (exploring when " +
    "no such pair is near): feeds each a wheat and waits up to 10 s for a lamb to " +
    "appear. Collects 2 wheat first when short. Returns whether a baby appeared.",
  requires: [{ item: "wheat", count: 2, via: "collectWheat" }],
});
async function breedSheep(bot) {
  if (!(await gatherRequirements(bot, breedSheep))) return false;
  const others = (entity) => Object.values(bot.entities).filter((other) => other.id !== entity.id &&
    other.name === "sheep" && other.position.distanceTo(entity.position) <= 8);
  const first = await findEntityOrExplore(bot, "sheep", (entity) => others(entity).length > 0);
  if (!first) return false;
  if (!(await getAnimal(bot, "sheep", first.position))) return false;
  const known = new Set(Object.keys(bot.entities).map(Number));
  let born = null;
  const onSpawn = (entity) => {
    if (entity.name === "sheep" && !known.has(entity.id) && entity.position.distanceTo(bot.entity.position) <= 16) born = entity;
  };
  bot.on("entitySpawn", onSpawn);
  try {
    if ((await feedAnimals(bot, 1, "sheep")) < 2) return false;
    for (let tick = 0; tick < 200 && !born; tick += 5) await bot.waitForTicks(5);
  } finally {
    bot.removeListener("entitySpawn", onSpawn);
  }
  bot.chat(born ? "I bred two sheep: a baby sheep appeared" : "I fed two sheep but no baby appeared");
  return Boolean(born);
}
