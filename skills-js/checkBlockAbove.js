skill({
  category: "primitive",
  description: "Whether the block right above `position` (a Vec3 or {x, y, z}) is `type` (a " +
    "name, a glob or a list of them). Returns true or false.",
});
function checkBlockAbove(bot, type, position) {
  const block = bot.blockAt(new Vec3(position.x, position.y, position.z).floored().offset(0, 1, 0));
  return Boolean(block) && itemMatches(type, block.name);
}
