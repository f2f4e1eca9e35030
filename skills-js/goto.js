skill({
  category: "primitive",
  description: "Walks to within 1 block of (x, y, z) (plain numbers, or a Vec3 as x) with the " +
    "pathfinder. Returns true once there; false, with a chat saying why, when there is no path.",
});
async function goto(bot, x, y, z) {
  const target = typeof x === "object" ? new Vec3(x.x, x.y, x.z) : new Vec3(x, y, z);
  if (![target.x, target.y, target.z].every(Number.isFinite)) {
    throw new Error(`goto: expects numbers x, y, z or a Vec3, got ${x}, ${y}, ${z}`);
  }
  const { x: gx, y: gy, z: gz } = target.floored();
  try {
    await bot.pathfinder.goto(new GoalNear(gx, gy, gz, 1));
    return true;
  } catch (err) {
    bot.chat(`I cannot get to ${gx}, ${gy}, ${gz}: ${err.message}`);
    return false;
  }
}
