skill({
  category: "primitive",
  description: "Walks next to `block`, digs it with bot.dig (with the best tool carried, " +
    "when one helps) and walks onto what drops within `radius` blocks of it. Returns true " +
    "once the block is dug, false when it cannot be reached or is gone.",
});
async function digAndPickUp(bot, block, radius = 4) {
  const { x, y, z } = block.position;
  try {
    await bot.pathfinder.goto(new GoalGetToBlock(x, y, z));
  } catch (err) {
    return false;
  }
  const current = bot.blockAt(block.position);
  if (!current || current.name !== block.name) return false;
  await bot.tool.equipForBlock(current);
  try {
    await bot.dig(current);
  } catch (err) {
    return false;
  }
  // Drops may not be picked up for 10 ticks; plants above the dug block fall first.
  await bot.waitForTicks(10);
  await pickUpItems(bot, current.position.offset(0.5, 0, 0.5), radius);
  return true;
}
