skill({
  category: "primitive",
  description: "Whether any of the 6 blocks touching (x, y, z) (above, below and the 4 sides) " +
    "is one of `types` (a name, a glob like \"*_log\", or a list of them). Takes plain " +
    "numbers or a Vec3 as x. Returns true or false.",
});
function checkAdjacentBlock(bot, types, x, y, z) {
  const at = (typeof x === "object" ? new Vec3(x.x, x.y, x.z) : new Vec3(x, y, z)).floored();
  const sides = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
  return sides.some(([dx, dy, dz]) => {
    const block = bot.blockAt(at.offset(dx, dy, dz));
    return Boolean(block) && itemMatches(types, block.name);
  });
}
