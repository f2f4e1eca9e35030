skill({
  category: "primitive",
  description: "Walks to the chest at `chestPosition` and puts into it what `itemsToDeposit` " +
    "asks for ({name: count}), as much of each as the inventory holds. Chats what it stored " +
    "and what it did not have; returns true when everything went in.",
});
async function depositItemIntoChest(bot, chestPosition, itemsToDeposit) {
  const done = await transferWithChest(bot, chestPosition, itemsToDeposit, true);
  if (!done) return false;
  const { position: { x, y, z }, moved, short } = done;
  if (moved.length > 0) bot.chat(`I put ${moved.join(", ")} into the chest at ${x},${y},${z}`);
  if (short.length > 0) bot.chat(`I could not deposit: ${short.join(", ")}`);
  return short.length === 0;
}
