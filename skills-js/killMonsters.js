skill({
  category: "primitive",
  description: "Kills `count` hostile mobs (zombie, skeleton, spider, creeper, ...; or only " +
    "`type`), nearest first within 48 blocks, after putting on the best armour and sword " +
    "carried. Stops and chats \"I lost the combat.\" if the bot dies. Returns how many it killed.",
});
async function killMonsters(bot, type = null, count = 1) {
  // Hostile by the registry, plus the ones it files as plain mobs or animals.
  const ALSO_HOSTILE = ["slime", "magma_cube", "phantom", "ghast", "shulker", "hoglin"];
  const hostile = (entity) => (type !== null ? entity.name === type
    : entity.type === "hostile" || ALSO_HOSTILE.includes(entity.name));
  let died = false;
  const onDeath = () => {
    died = true;
  };
  bot.on("death", onDeath);
  let killed = 0;
  try {
    await equipArmor(bot);
    while (killed < count && !died) {
      const target = bot.nearestEntity((entity) => hostile(entity) &&
        entity.position.distanceTo(bot.entity.position) <= 48);
      if (!target) {
        bot.chat(`No ${type ?? "hostile mob"} nearby, please explore first`);
        break;
      }
      const won = await killMob(bot, target.name);
      if (died) break;
      if (!won) break;
      killed += 1;
    }
  } finally {
    bot.removeListener("death", onDeath);
  }
  if (died) bot.chat("I lost the combat.");
  else if (killed > 0 && killed < count) bot.chat(`I could only kill ${killed} of ${count} ${type ?? "hostile mobs"}`);
  return killed;
}
