skill({
  category: "primitive",
  description: "Whether any of the 4 horizontal neighbours of `position` (east, west, south, " +
    "north, at the same height) is `type` (a name, a glob or a list of them). Returns true " +
    "when at least one is, else false.",
});
function checkBlocksAround(bot, type, position) {
  const at = new Vec3(position.x, position.y, position.z).floored();
  return [[1, 0], [-1, 0], [0, 1], [0, -1]].some(([dx, dz]) => {
    const block = bot.blockAt(at.offset(dx, 0, dz));
    return Boolean(block) && itemMatches(type, block.name);
  });
}
