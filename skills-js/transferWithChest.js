skill({
  category: "primitive",
  description: "Walks to the chest at `chestPosition` and moves what `items` asks for " +
    "({name: count}) into it (`into` true) or out of it: as much of each as the giving side " +
    "holds. Returns {position, moved, short} (lists such as \"3 stick\" and \"2 more stick\"), " +
    "or null when there is no chest there.",
});
async function transferWithChest(bot, chestPosition, items, into) {
  const block = await moveToChest(bot, chestPosition);
  if (!block) return null;
  const chest = await bot.openContainer(block);
  const moved = [];
  const short = [];
  try {
    for (const [name, wanted] of Object.entries(items ?? {})) {
      const item = mcData.itemsByName[name];
      if (!item) {
        bot.chat(`There is no item called ${name}`);
        short.push(`${wanted} more ${name}`);
        continue;
      }
      const before = bot.inventory.count(item.id);
      const inChest = chest.containerItems().filter((stack) => stack.type === item.id).reduce((sum, stack) => sum + stack.count, 0);
      const amount = Math.min(wanted, into ? before : inChest);
      if (amount > 0) {
        try {
          await (into ? chest.deposit(item.id, null, amount) : chest.withdraw(item.id, null, amount));
        } catch (err) {
          bot.chat(into ? `I could not put ${name} into the chest: ${err.message}` : `I could not take ${name} out of the chest: ${err.message}`);
        }
      }
      const done = into ? before - bot.inventory.count(item.id) : bot.inventory.count(item.id) - before;
      if (done > 0) moved.push(`${done} ${name}`);
      if (done < wanted) short.push(`${wanted - done} more ${name}`);
    }
  } finally {
    chest.close();
  }
  return { position: block.position, moved, short };
}
