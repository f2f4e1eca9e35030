skill({
  category: "breed",
  description: "Breeds two chickens standing within 8 blocks of each other (exploring when " +
    "no such pair is near): feeds each a wheat seed and waits up to 10 s for a chick to " +
    "appear. Collects 2 wheat seeds first when short. Returns whether a baby appeared.",
  requires: [{ item: "wheat_seeds", count: 2, via: "collectWheatSeeds" }],
});
async function breedChicken(bot) {
  if (!(await gatherRequirements(bot, breedChicken))) return false;
  const others = (entity) => Object.values(bot.entities).filter((other) => other.id !== entity.id &&
    other.name === "chicken" && other.position.distanceTo(entity.position) <= 8);
  const first = await findEntityOrExplore(bot, "chicken", (entity) => others(entity).length > 0);
  if (!first) return false;
  if (!(await getAnimal(bot, "chicken", first.position))) return false;
  const known = new Set(Object.keys(bot.entities).map(Number));
  let born = null;
  const onSpawn = (entity) => {
    if (entity.name === "chicken" && !known.has(entity.id) && entity.position.distanceTo(bot.entity.position) <= 16) born = entity;
  };
  bot.on("entitySpawn", onSpawn);
  try {
    if ((await feedAnimals(bot, 1, "chicken")) < 2) return false;
    for (let tick = 0; tick < 200 && !born; tick += 5) await bot.waitForTicks(5);
  } finally {
    bot.removeListener("entitySpawn", onSpawn);
  }
  bot.chat(born ? "I bred two chickens: a baby chicken appeared" : "I fed two chickens but no baby appeared");
  return Boolean(born);
}
