skill({
  category: "primitive",
  description: "Takes back blocks the bot placed: for each name in `nameArray` and the " +
    "position at the same index of `positionArray`, digs the block when it is still there and " +
    "picks it up. Returns how many it took back.",
});
async function givePlacedItemBack(bot, nameArray, positionArray) {
  const names = Array.isArray(nameArray) ? nameArray : [nameArray];
  const positions = Array.isArray(positionArray) ? positionArray : [positionArray];
  let taken = 0;
  const skipped = [];
  for (let i = 0; i < names.length; i++) {
    const position = positions[i];
    if (!position) continue;
    const at = new Vec3(position.x, position.y, position.z).floored();
    const block = bot.blockAt(at);
    if (!block || block.name !== names[i]) {
      skipped.push(`${names[i]} at ${at.x},${at.y},${at.z}`);
      continue;
    }
    taken += await bot.collectBlock.collect(block, { ignoreNoPath: true });
  }
  if (skipped.length > 0) bot.chat(`I could not take back: ${skipped.join(", ")} (not there)`);
  if (taken > 0) bot.chat(`I took back ${taken} placed block${taken === 1 ? "" : "s"}`);
  return taken;
}
