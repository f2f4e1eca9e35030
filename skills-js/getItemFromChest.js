skill({
  category: "primitive",
  description: "Walks to the chest at `chestPosition` and takes out what `itemsToGet` asks for " +
    "({name: count}), as much of each as the chest holds. Chats what it took and what the " +
    "chest lacked (\"... lacks: 2 more stick\"); returns true when it got everything.",
});
async function getItemFromChest(bot, chestPosition, itemsToGet) {
  const block = await moveToChest(bot, chestPosition);
  if (!block) return false;
  const { x, y, z } = block.position;
  const chest = await bot.openContainer(block);
  const taken = [];
  const lacking = [];
  try {
    for (const [name, wanted] of Object.entries(itemsToGet ?? {})) {
      const item = mcData.itemsByName[name];
      if (!item) {
        bot.chat(`There is no item called ${name}`);
        lacking.push(`${wanted} more ${name}`);
        continue;
      }
      const inChest = chest.containerItems().filter((stack) => stack.type === item.id).reduce((sum, stack) => sum + stack.count, 0);
      const before = bot.inventory.count(item.id);
      const amount = Math.min(wanted, inChest);
      if (amount > 0) {
        try {
          await chest.withdraw(item.id, null, amount);
        } catch (err) {
          bot.chat(`I could not take ${name} out of the chest: ${err.message}`);
        }
      }
      const got = bot.inventory.count(item.id) - before;
      if (got > 0) taken.push(`${got} ${name}`);
      if (got < wanted) lacking.push(`${wanted - got} more ${name}`);
    }
  } finally {
    chest.close();
  }
  if (taken.length > 0) bot.chat(`I took ${taken.join(", ")} from the chest at ${x},${y},${z}`);
  if (lacking.length > 0) bot.chat(`The chest at ${x},${y},${z} lacks: ${lacking.join(", ")}`);
  return lacking.length === 0;
}
