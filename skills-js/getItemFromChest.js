skill({
  category: "primitive",
  description: "Walks to the chest at `chestPosition` and takes out what `itemsToGet` asks for " +
    "({name: count}), as much of each as the chest holds. Chats what it took and what the " +
    "chest lacked (\"... lacks: 2 more stick\"); returns true when it got everything.",
});
async function getItemFromChest(bot, chestPosition, itemsToGet) {
  const done = await transferWithChest(bot, chestPosition, itemsToGet, false);
  if (!done) return false;
  const { position: { x, y, z }, moved, short } = done;
  if (moved.length > 0) bot.chat(`I took ${moved.join(", ")} from the chest at ${x},${y},${z}`);
  if (short.length > 0) bot.chat(`The chest at ${x},${y},${z} lacks: ${short.join(", ")}`);
  return short.length === 0;
}
