skill({
  category: "primitive",
  description: "Benchmark set-up (the bot must be op): moves the bot `dx` blocks along x and " +
    "`dz` along z (100 each by default) and drops it from height 256 in creative mode (no fall " +
    "damage), empties its inventory, and leaves it in survival on peaceful: a clean start for " +
    "the next round.",
});
async function respawnAndClear(bot, dx = 100, dz = 100) {
  const start = bot.entity.position;
  bot.chat("/gamemode creative");
  bot.chat(`/tp ${bot.username} ${Math.floor(start.x) + dx + 0.5} 256.0 ${Math.floor(start.z) + dz + 0.5}`);
  const moved = () => bot.entity.position.xzDistanceTo(start) > 0.6 * Math.hypot(dx, dz);
  for (let tick = 0; tick < 100 && !moved(); tick++) await bot.waitForTicks(1);
  if (!moved()) throw new Error("respawnAndClear: the server did not teleport the bot");
  for (let tick = 0; tick < 600 && !bot.entity.onGround; tick++) await bot.waitForTicks(1);
  bot.chat(`/clear ${bot.username}`);
  // Up to 10 s for each reply: a loaded server (benchmark lanes, tests side by side) can take
  // seconds; the waits end as soon as the change arrives.
  for (let tick = 0; tick < 200 && bot.inventory.items().length > 0; tick++) await bot.waitForTicks(1);
  bot.chat("/gamemode survival");
  bot.chat("/difficulty peaceful");
  for (let tick = 0; tick < 200 && bot.game.gameMode !== "survival"; tick++) await bot.waitForTicks(1);
  return bot.inventory.items().length === 0 && bot.entity.onGround && bot.game.gameMode === "survival";
}
