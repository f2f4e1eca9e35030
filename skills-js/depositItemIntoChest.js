skill({
  category: "primitive",
  description: "Walks to the chest at `chestPosition` and puts into it what `itemsToDeposit` " +
    "asks for ({name: count}), as much of each as the inventory holds. Chats what it stored " +
    "and what it did not have; returns true when everything went in.",
});
async function depositItemIntoChest(bot, chestPosition, itemsToDeposit) {
  const block = await moveToChest(bot, chestPosition);
  if (!block) return false;
  const { x, y, z } = block.position;
  const chest = await bot.openContainer(block);
  const stored = [];
  const short = [];
  try {
    for (const [name, wanted] of Object.entries(itemsToDeposit ?? {})) {
      const item = mcData.itemsByName[name];
      if (!item) {
        bot.chat(`There is no item called ${name}`);
        short.push(`${wanted} more ${name}`);
        continue;
      }
      const before = bot.inventory.count(item.id);
      const amount = Math.min(wanted, before);
      if (amount > 0) {
        try {
          await chest.deposit(item.id, null, amount);
        } catch (err) {
          bot.chat(`I could not put ${name} into the chest: ${err.message}`);
        }
      }
      const put = before - bot.inventory.count(item.id);
      if (put > 0) stored.push(`${put} ${name}`);
      if (put < wanted) short.push(`${wanted - put} more ${name}`);
    }
  } finally {
    chest.close();
  }
  if (stored.length > 0) bot.chat(`I put ${stored.join(", ")} into the chest at ${x},${y},${z}`);
  if (short.length > 0) bot.chat(`I could not deposit: ${short.join(", ")}`);
  return short.length === 0;
}
