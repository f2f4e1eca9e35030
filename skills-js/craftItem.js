skill({
  category: "primitive",
  description: "Crafts `count` of the item `name`. Recipes that need a 3x3 grid use a crafting " +
    "table within 32 blocks, or place the one in the inventory beside the bot and take it " +
    "back afterwards. Chats \"I cannot make X because I need: ...\" and returns false when " +
    "ingredients or a table are missing; returns true once crafted.",
});
async function craftItem(bot, name, count = 1) {
  const item = mcData.itemsByName[name];
  if (!item) throw new Error(`craftItem: no item named ${name}`);
  const byHand = bot.recipesFor(item.id, null, count, null)[0];
  let table = byHand ? null : bot.findBlock({ matching: mcData.blocksByName.crafting_table.id, maxDistance: 32 });
  let placedTable = false;
  if (!byHand && !table && bot.inventory.count("crafting_table") > 0 && bot.recipesAll(item.id, null, true).length > 0) {
    table = await placeItem(bot, "crafting_table", await findSuitablePosition(bot));
    placedTable = Boolean(table);
  }
  const recipe = byHand ?? (table ? bot.recipesFor(item.id, null, count, table)[0] : undefined);
  try {
    if (!recipe) {
      failedCraftFeedback(bot, name, item, table, count);
      return false;
    }
    if (table) await bot.pathfinder.goto(new GoalNear(table.position.x, table.position.y, table.position.z, 3));
    await bot.craft(recipe, Math.ceil(count / recipe.result.count), table);
    bot.chat(`I crafted ${count} ${name}`);
    return true;
  } finally {
    if (placedTable) await bot.collectBlock.collect(bot.blockAt(table.position));
  }
}
