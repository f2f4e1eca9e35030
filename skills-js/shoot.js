skill({
  category: "primitive",
  description: "Shoots `target` (an entity, or a mob name for the nearest one within 48 " +
    "blocks) with `weapon` (\"bow\" or \"crossbow\") and the arrows carried, through " +
    "bot.hawkEye (aiming above it for the arrow's drop) until it is gone, the arrows run out " +
    "or 30 seconds pass. Returns true when the target is gone.",
});
async function shoot(bot, weapon, target) {
  if (!["bow", "crossbow"].includes(weapon)) {
    bot.chat(`I cannot shoot with ${weapon}: use a bow or a crossbow`);
    return false;
  }
  for (const [item, have] of [[weapon, bot.inventory.count(weapon)], ["arrow", bot.inventory.count("arrow")]]) {
    if (have === 0) {
      bot.chat(`I cannot shoot because I need: 1 more ${item}`);
      return false;
    }
  }
  const aimed = typeof target === "string"
    ? bot.nearestEntity((entity) => entity.name === target && entity.position.distanceTo(bot.entity.position) <= 48)
    : target;
  if (!aimed || !bot.entities[aimed.id]) {
    bot.chat(`No ${typeof target === "string" ? target : target?.name ?? "target"} nearby, please explore first`);
    return false;
  }
  bot.hawkEye.autoAttack(aimed, weapon);
  const gone = await waitForMobShot(bot, aimed, 30);
  bot.hawkEye.stop();
  if (gone) {
    bot.chat(`I killed ${aimed.name}`);
  } else {
    bot.chat(`I shot at the ${aimed.name} but it is still alive`);
  }
  return gone;
}
