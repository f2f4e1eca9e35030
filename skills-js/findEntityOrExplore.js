skill({
  category: "primitive",
  description: "Finds the nearest entity named `names` (a name or a list) within 48 blocks " +
    "that `accept` (optional) allows, exploring for up to `tries` minutes when there is none: " +
    "a minute at a time in one direction, turning to a new one when a minute is up or the way " +
    "is shut. Returns the entity, or null after chatting \"No X nearby, please explore first\".",
});
async function findEntityOrExplore(bot, names, accept = () => true, tries = 2) {
  const wanted = Array.isArray(names) ? names : [names];
  const find = () => bot.nearestEntity((entity) => wanted.includes(entity.name) &&
    entity.position.distanceTo(bot.entity.position) <= 48 && accept(entity));
  const directions = [new Vec3(1, 0, 0), new Vec3(1, 0, 1), new Vec3(0, 0, 1), new Vec3(-1, 0, 1),
    new Vec3(-1, 0, 0), new Vec3(-1, 0, -1), new Vec3(0, 0, -1), new Vec3(1, 0, -1)];
  let found = find();
  // A way shut at once (water, a cliff) returns early: the time it leaves goes to the next
  // way, three eighths of a turn on, so that every direction comes up before any comes again.
  const deadline = Date.now() + tries * 60 * 1000;
  let turn = Math.floor(Math.random() * directions.length);
  while (!found && Date.now() < deadline - 1000) {
    const direction = directions[turn % directions.length];
    turn += 3;
    found = await exploreUntil(bot, direction, Math.min(60, (deadline - Date.now()) / 1000), find);
  }
  if (!found) bot.chat(`No ${wanted.join(" or ")} nearby, please explore first`);
  return found ?? null;
}
