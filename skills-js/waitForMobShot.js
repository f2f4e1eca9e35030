skill({
  category: "primitive",
  description: "Waits, during a bow fight, until `entity` is gone (dead, despawned or out of " +
    "sight) or the shooting stops (event auto_shot_stopped, which shoot emits). Resolves true " +
    "when the entity is gone, false when the shooting stopped first or after `timeout` seconds.",
});
async function waitForMobShot(bot, entity, timeout = 300) {
  return await waitForMobRemoved(bot, entity, timeout, "auto_shot_stopped");
}
