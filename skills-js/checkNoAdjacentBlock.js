skill({
  category: "primitive",
  description: "Whether none of the 6 blocks touching (x, y, z) is one of `types` (a name, a " +
    "glob or a list): the opposite of checkAdjacentBlock. Takes plain numbers or a Vec3 as x. " +
    "Returns true or false.",
});
function checkNoAdjacentBlock(bot, types, x, y, z) {
  return !checkAdjacentBlock(bot, types, x, y, z);
}
