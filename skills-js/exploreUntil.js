skill({
  category: "primitive",
  description: "Walks in `direction` (a Vec3 of -1, 0 and 1; down digs) for up to `maxTime` " +
    "seconds, checking `callback` every second; stops as soon as it returns something truthy " +
    "and returns that, or null when time runs out or the pathfinder finds no way on from where " +
    "the bot stands.",
});
async function exploreUntil(bot, direction, maxTime = 60, callback = () => null) {
  const found = await callback();
  if (found) return found;
  const deadline = Date.now() + maxTime * 1000;
  const step = new Vec3(direction.x, direction.y, direction.z);
  // A goal the pathfinder gives up on twice from the same spot is a way that is shut (lava,
  // water, a wall of bedrock): the rest of the time would be spent standing there.
  let stuck = 0;
  while (Date.now() < deadline && stuck < 2) {
    const here = bot.entity.position.floored();
    const goal = step.x === 0 && step.z === 0
      // Never into the bedrock floor (vanilla's is uneven from minY up to minY + 4).
      ? new GoalY(Math.max(here.y + step.y * 8, bot.game.minY + 5))
      : new GoalNearXZ(here.x + step.x * 16, here.z + step.z * 16, 2);
    bot.pathfinder.setGoal(goal);
    for (let waited = 0; waited < 20 && Date.now() < deadline; waited++) {
      await bot.waitForTicks(20);
      const result = await callback();
      if (result) {
        bot.pathfinder.stop();
        return result;
      }
      if (!bot.pathfinder.isMoving()) break;
    }
    stuck = bot.entity.position.floored().distanceTo(here) < 1 ? stuck + 1 : 0;
  }
  bot.pathfinder.stop();
  return null;
}
