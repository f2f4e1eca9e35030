skill({
  category: "primitive",
  description: "Kills the nearest living `mobName` within 48 blocks: equips the best sword " +
    "(or axe) carried, fights it until it is gone or `timeout` seconds pass, then picks up " +
    "the drops around where it died. Chats \"I killed X\" and returns true; chats \"No X " +
    "nearby, please explore first\" and returns false when there is none.",
});
async function killMob(bot, mobName, timeout = 300) {
  if (!mcData.entitiesByName[mobName]) throw new Error(`killMob: no entity named ${mobName}`);
  const target = bot.nearestEntity((entity) => entity.name === mobName &&
    entity.position.distanceTo(bot.entity.position) <= 48);
  if (!target) {
    bot.chat(`No ${mobName} nearby, please explore first`);
    return false;
  }
  if (countItems(bot, "*_sword") > 0) await equipSword(bot);
  else if (countItems(bot, "*_axe") > 0) await equipAxe(bot);

  // Listen before the first hit, so that a quick death is not missed.
  const removed = waitForMobRemoved(bot, target, timeout);
  let settled = false;
  removed.then(() => { settled = true; }, () => { settled = true; });
  const fight = bot.pvp.attack(target).catch(() => {});
  let lastSeen = target.position;
  while (!settled) {
    const live = bot.entities[target.id];
    if (live) lastSeen = live.position;
    await bot.waitForTicks(4);
  }
  const gone = await removed;
  bot.pvp.stop();
  bot.pathfinder.stop();
  await fight;
  if (!gone) {
    bot.chat(`I could not kill the ${mobName} within ${timeout} seconds`);
    return false;
  }

  // The loot pops out where it died and may roll a little: walk onto each item near there.
  await bot.waitForTicks(10);
  const ground = (cell) => {
    let at = cell;
    for (let step = 0; step < 4; step++) {
      const below = bot.blockAt(at.offset(0, -1, 0));
      if (!below || below.boundingBox !== "empty") break;
      at = at.offset(0, -1, 0);
    }
    return at;
  };
  const drops = () => Object.values(bot.entities)
    .filter((entity) => entity.name === "item" && entity.position.distanceTo(lastSeen) <= 4);
  for (let pass = 0; pass < 3 && drops().length > 0; pass++) {
    for (const drop of drops()) {
      if (!bot.entities[drop.id]) continue;
      const at = ground(drop.position.floored());
      if (bot.entity.position.floored().equals(at)) {
        // Standing on it already without picking it up: step off and back on.
        await bot.pathfinder.goto(new GoalInvert(new GoalBlock(at.x, at.y, at.z))).catch(() => {});
      }
      await bot.pathfinder.goto(new GoalBlock(at.x, at.y, at.z)).catch(() => {});
      for (let tick = 0; tick < 10 && bot.entities[drop.id]; tick++) await bot.waitForTicks(1);
    }
  }
  bot.chat(`I killed ${mobName}`);
  return true;
}
