skill({
  category: "primitive",
  description: "Opens the chest `chestBlock` (walking to it when out of reach), reads what it " +
    "holds and closes it. Chats \"Chest at X,Y,Z holds: ...\" or \"Chest at X,Y,Z is empty\"; " +
    "returns {name: count}, or null when it cannot be opened.",
});
async function listItemsInChest(bot, chestBlock) {
  if (!chestBlock || !chestBlock.position) throw new TypeError("listItemsInChest expects a chest block, e.g. from moveToChest");
  const block = await moveToChest(bot, chestBlock.position);
  if (!block) return null;
  const { x, y, z } = block.position;
  let chest;
  try {
    chest = await bot.openContainer(block);
  } catch (err) {
    bot.chat(`I cannot open the chest at ${x},${y},${z}: ${err.message}`);
    return null;
  }
  const contents = {};
  try {
    for (const item of chest.containerItems()) contents[item.name] = (contents[item.name] ?? 0) + item.count;
  } finally {
    chest.close();
  }
  const listed = Object.entries(contents).map(([name, count]) => `${count} ${name}`);
  bot.chat(listed.length === 0 ? `Chest at ${x},${y},${z} is empty` : `Chest at ${x},${y},${z} holds: ${listed.join(", ")}`);
  return contents;
}
