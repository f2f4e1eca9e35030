skill({
  category: "primitive",
  description: "Shoots `target` (an entity, or a mob name for the nearest one within 48 " +
    "blocks) with `weapon` (\"bow\" or \"crossbow\") and the arrows carried: aims at its eyes, " +
    "a little higher with distance, fully draws, releases, up to 10 shots until it is gone. " +
    "Emits auto_shot_stopped at the end; returns true when the target is gone.",
});
async function shoot(bot, weapon, target) {
  const WEAPONS = ["bow", "crossbow"];
  const ARROWS = ["arrow", "spectral_arrow", "tipped_arrow"];
  if (!WEAPONS.includes(weapon)) {
    bot.chat(`I cannot shoot with ${weapon}: use a bow or a crossbow`);
    return false;
  }
  if (!bot.inventory.findInventoryItem(weapon)) {
    bot.chat(`I cannot shoot because I need: 1 more ${weapon}`);
    return false;
  }
  const arrows = () => ARROWS.reduce((sum, name) => sum + bot.inventory.count(name), 0);
  if (arrows() === 0) {
    bot.chat("I cannot shoot because I need: 1 more arrow");
    return false;
  }
  const name = typeof target === "string" ? target : target?.name;
  const aimed = typeof target === "string"
    ? bot.nearestEntity((entity) => entity.name === target && entity.position.distanceTo(bot.entity.position) <= 48)
    : target;
  if (!aimed || typeof aimed.id !== "number" || !bot.entities[aimed.id]) {
    bot.chat(`No ${name ?? "target"} nearby, please explore first`);
    return false;
  }
  const height = aimed.height ?? mcData.entitiesByName[aimed.name]?.height ?? 1.6;
  // A fully drawn arrow leaves at about 3 blocks a tick and falls 0.05 blocks a tick²:
  // over d blocks it drops about d² / 360, so aim that much above the eyes.
  const aim = async () => {
    const live = bot.entities[aimed.id];
    if (!live) return false;
    const eyes = live.position.offset(0, height * 0.85, 0);
    const distance = eyes.distanceTo(bot.entity.position.offset(0, 1.62, 0));
    await bot.lookAt(eyes.offset(0, (distance * distance) / 360, 0));
    return true;
  };
  await bot.equip(weapon, "hand");
  let shots = 0;
  try {
    while (shots < 10 && bot.entities[aimed.id] && arrows() > 0) {
      if (!(await aim())) break;
      if (weapon === "bow") {
        await bot.activateItem();
        await bot.waitForTicks(20); // a full draw
        if (!(await aim())) {
          await bot.deactivateItem();
          break;
        }
        await bot.deactivateItem();
      } else {
        await bot.activateItem();
        await bot.waitForTicks(26); // the crossbow charges in 25 ticks
        await bot.deactivateItem();
        if (!(await aim())) break;
        await bot.activateItem(); // a loaded crossbow fires at once
        await bot.waitForTicks(2);
        await bot.deactivateItem();
      }
      shots += 1;
      await bot.waitForTicks(10); // let the arrow land
    }
  } finally {
    bot.emit("auto_shot_stopped", aimed);
  }
  if (!bot.entities[aimed.id]) {
    bot.chat(`I killed ${aimed.name}`);
    return true;
  }
  bot.chat(`I shot at the ${aimed.name} ${shots} time${shots === 1 ? "" : "s"} but it is still alive`);
  return false;
}
