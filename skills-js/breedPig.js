skill({
  category: "breed",
  description: "Breeds two pigs standing within 8 blocks of each other (exploring when " +
    "no such pair is near): feeds each a carrot and waits up to 10 s for a piglet to " +
    "appear. Collects 2 carrots first when short. Returns whether a baby appeared.",
  requires: [{ item: "carrot", count: 2, via: "collectCarrots" }],
});
async function breedPig(bot) {
  if (!(await gatherRequirements(bot, breedPig))) return false;
  const others = (entity) => Object.values(bot.entities).filter((other) => other.id !== entity.id &&
    other.name === "pig" && other.position.distanceTo(entity.position) <= 8);
  const first = await findEntityOrExplore(bot, "pig", (entity) => others(entity).length > 0);
  if (!first) return false;
  if (!(await getAnimal(bot, "pig", first.position))) return false;
  const known = new Set(Object.keys(bot.entities).map(Number));
  let born = null;
  const onSpawn = (entity) => {
    if (entity.name === "pig" && !known.has(entity.id) && entity.position.distanceTo(bot.entity.position) <= 16) born = entity;
  };
  bot.on("entitySpawn", onSpawn);
  try {
    if ((await feedAnimals(bot, 1, "pig")) < 2) return false;
    for (let tick = 0; tick < 200 && !born; tick += 5) await bot.waitForTicks(5);
  } finally {
    bot.removeListener("entitySpawn", onSpawn);
  }
  bot.chat(born ? "I bred two pigs: a baby pig appeared" : "I fed two pigs but no baby appeared");
  return Boolean(born);
}
