skill({
  category: "primitive",
  description: "Benchmark set-up (the bot must be op): summons `n` mobs of `type` around " +
    "the bot, each at a random offset of `r` to `2r` blocks along x and along z, and returns " +
    "how many of them it then sees.",
});
async function summonMob(bot, n = 1, r = 5, type = "zombie") {
  if (!mcData.entitiesByName[type]) throw new Error(`summonMob: no entity named ${type}`);
  const offset = () => (Math.random() < 0.5 ? -1 : 1) * (r + Math.random() * r);
  const here = bot.entity.position;
  const count = () => Object.values(bot.entities).filter((entity) => entity.name === type &&
    entity.position.distanceTo(here) <= 3 * r + 2).length;
  const before = count();
  for (let i = 0; i < n; i++) {
    const x = (here.x + offset()).toFixed(1);
    const z = (here.z + offset()).toFixed(1);
    bot.chat(`/summon minecraft:${type} ${x} ${here.y.toFixed(1)} ${z}`);
  }
  for (let tick = 0; tick < 60 && count() < before + n; tick++) await bot.waitForTicks(1);
  return count() - before;
}
