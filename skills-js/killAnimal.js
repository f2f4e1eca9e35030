skill({
  category: "primitive",
  description: "Kills the nearest farm animal (cow, pig, sheep, chicken, rabbit, goat, " +
    "mooshroom) within 48 blocks, or the nearest of `type`, with killMob, and picks up its " +
    "drops. Chats \"I killed X\" and returns true, or \"No X nearby, please explore first\".",
});
async function killAnimal(bot, type = null) {
  const FARM = ["cow", "pig", "sheep", "chicken", "rabbit", "goat", "mooshroom"];
  if (type !== null) return await killMob(bot, type);
  const nearest = bot.nearestEntity((entity) => FARM.includes(entity.name) &&
    entity.position.distanceTo(bot.entity.position) <= 48);
  if (!nearest) {
    bot.chat("No farm animal nearby, please explore first");
    return false;
  }
  return await killMob(bot, nearest.name);
}
