skill({
  category: "primitive",
  description: "Walks to the chest at `chestPosition` (a Vec3 or {x, y, z}) and lists what it " +
    "holds in chat (\"Chest at X,Y,Z holds: ...\"). Returns {name: count}, or null when there " +
    "is no chest there or it cannot be opened.",
});
async function checkItemInsideChest(bot, chestPosition) {
  const block = await moveToChest(bot, chestPosition);
  if (!block) return null;
  return await listItemsInChest(bot, block);
}
