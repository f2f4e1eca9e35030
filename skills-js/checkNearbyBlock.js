skill({
  category: "primitive",
  description: "Whether any block in the square of radius `r` around (x, y, z), at height y " +
    "only (the centre included), is one of `types` (a name, a glob or a list). Takes plain " +
    "numbers or a Vec3 as x (then the radius is the third argument). Returns true or false.",
});
function checkNearbyBlock(bot, types, x, y, z, r) {
  let radius = r;
  let at;
  if (typeof x === "object") {
    at = new Vec3(x.x, x.y, x.z).floored();
    radius = y;
  } else {
    at = new Vec3(x, y, z).floored();
  }
  radius = Math.max(0, Math.floor(radius ?? 1));
  for (let dx = -radius; dx <= radius; dx++) {
    for (let dz = -radius; dz <= radius; dz++) {
      const block = bot.blockAt(at.offset(dx, 0, dz));
      if (block && itemMatches(types, block.name)) return true;
    }
  }
  return false;
}
