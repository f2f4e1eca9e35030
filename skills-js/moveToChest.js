skill({
  category: "primitive",
  description: "Walks to within reach of the chest (or barrel) at `chestPosition` (a Vec3 or " +
    "{x, y, z}) and returns its block. Returns null, chatting \"No chest at X,Y,Z\", when the " +
    "block there is not a chest, or when it cannot be reached.",
});
async function moveToChest(bot, chestPosition) {
  const CONTAINERS = ["chest", "trapped_chest", "barrel", "ender_chest"];
  const isChest = (block) => Boolean(block) && (CONTAINERS.includes(block.name) || block.name.endsWith("shulker_box"));
  if (!chestPosition || ![chestPosition.x, chestPosition.y, chestPosition.z].every(Number.isFinite)) {
    throw new Error(`moveToChest: expects a position, got ${chestPosition}`);
  }
  const at = new Vec3(chestPosition.x, chestPosition.y, chestPosition.z).floored();
  const where = `${at.x},${at.y},${at.z}`;
  let block = bot.blockAt(at);
  if (!block) {
    // Too far for its chunk to be loaded: walk towards it first, then look again.
    await bot.pathfinder.goto(new GoalNear(at.x, at.y, at.z, 2)).catch(() => {});
    block = bot.blockAt(at);
  }
  if (!isChest(block)) {
    bot.chat(`No chest at ${where}${block ? ` (there is ${block.name})` : ""}`);
    return null;
  }
  if (bot.entity.position.distanceTo(at.offset(0.5, 0.5, 0.5)) > 3.5) {
    try {
      await bot.pathfinder.goto(new GoalGetToBlock(at.x, at.y, at.z));
    } catch (err) {
      bot.chat(`I cannot get to the chest at ${where}: ${err.message}`);
      return null;
    }
  }
  return bot.blockAt(at);
}
