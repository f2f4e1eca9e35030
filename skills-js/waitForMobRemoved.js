skill({
  category: "primitive",
  description: "Waits until `entity` is gone: dead, despawned or out of sight (events " +
    "entityDead and entityGone for its id, or no longer in bot.entities), or until the event " +
    "`stopEvent` (when given) fires. Resolves true when the entity is gone, false after " +
    "`timeout` seconds or when the stop event came first.",
});
async function waitForMobRemoved(bot, entity, timeout = 300, stopEvent = null) {
  if (!entity || typeof entity.id !== "number") throw new TypeError("waitForMobRemoved expects an entity, e.g. bot.nearestEntity()");
  let removed = false;
  let stopped = false;
  const onRemoved = (other) => {
    if (other && other.id === entity.id) removed = true;
  };
  const onStopped = () => {
    stopped = true;
  };
  bot.on("entityGone", onRemoved);
  bot.on("entityDead", onRemoved);
  if (stopEvent) bot.on(stopEvent, onStopped);
  try {
    const deadline = Date.now() + timeout * 1000;
    while (!removed && !stopped && Date.now() < deadline) {
      if (!bot.entities[entity.id]) removed = true;
      else await bot.waitForTicks(2);
    }
    return removed || !bot.entities[entity.id];
  } finally {
    bot.removeListener("entityGone", onRemoved);
    bot.removeListener("entityDead", onRemoved);
    if (stopEvent) bot.removeListener(stopEvent, onStopped);
  }
}
