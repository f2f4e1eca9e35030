skill({
  category: "primitive",
  description: "Finds the nearest entity named `names` (a name or a list) within 48 blocks " +
    "that `accept` (optional) allows, exploring in random directions for up to a minute at " +
    "a time (`tries` times) when there is none. Returns the entity, or null after chatting " +
    "\"No X nearby, please explore first\".",
});
async function findEntityOrExplore(bot, names, accept = () => true, tries = 2) {
  const wanted = Array.isArray(names) ? names : [names];
  const find = () => bot.nearestEntity((entity) => wanted.includes(entity.name) &&
    entity.position.distanceTo(bot.entity.position) <= 48 && accept(entity));
  const directions = [new Vec3(1, 0, 0), new Vec3(1, 0, 1), new Vec3(0, 0, 1), new Vec3(-1, 0, 1),
    new Vec3(-1, 0, 0), new Vec3(-1, 0, -1), new Vec3(0, 0, -1), new Vec3(1, 0, -1)];
  let found = find();
  for (let attempt = 0; !found && attempt < tries; attempt++) {
    const direction = directions[Math.floor(Math.random() * directions.length)];
    found = await exploreUntil(bot, direction, 60, find);
  }
  if (!found) bot.chat(`No ${wanted.join(" or ")} nearby, please explore first`);
  return found ?? null;
}
