skill({
  category: "primitive",
  description: "Finds a cell next to the bot where a block can be placed: air (or water) " +
    "with a solid block below, not where the bot stands. Returns its position, or null.",
});
async function findSuitablePosition(bot) {
  const feet = bot.entity.position.floored();
  const open = (block) => block && (block.name === "air" || block.name === "cave_air" || block.name === "water");
  const solid = (block) => block && !open(block) && block.boundingBox !== "empty";
  for (const radius of [1, 2]) {
    for (let dx = -radius; dx <= radius; dx++) {
      for (let dz = -radius; dz <= radius; dz++) {
        if (Math.max(Math.abs(dx), Math.abs(dz)) !== radius) continue;
        for (const dy of [0, -1, 1]) {
          const cell = feet.offset(dx, dy, dz);
          if (open(bot.blockAt(cell)) && solid(bot.blockAt(cell.offset(0, -1, 0)))) return cell;
        }
      }
    }
  }
  return null;
}
