skill({
  category: "primitive",
  description: "Says in chat why `count` (1) of the item `name` (its registry entry `item`) " +
    "cannot be crafted: no recipe, \"I cannot make X because I need: a crafting table\" when " +
    "`craftingTable` is null and the recipe needs one, or the ingredients short for the " +
    "closest recipe (\"... I need: 2 more stick\"). Synchronous; returns the message.",
});
function failedCraftFeedback(bot, name, item, craftingTable, count = 1) {
  const recipes = bot.recipesAll(item.id, null, true);
  let message;
  if (recipes.length === 0) {
    message = `I cannot make ${name}: it has no crafting recipe`;
  } else if (recipes[0].requiresTable && !craftingTable) {
    message = `I cannot make ${name} because I need: a crafting table`;
  } else {
    // Of the recipes (one per plank type, say), report the one closest to being possible.
    const shortOf = (recipe) => {
      const times = Math.ceil(count / recipe.result.count);
      return recipe.delta
        .filter((entry) => entry.count < 0 && bot.inventory.count(entry.id) < -entry.count * times)
        .map((entry) => ({ id: entry.id, more: -entry.count * times - bot.inventory.count(entry.id) }));
    };
    const total = (short) => short.reduce((sum, entry) => sum + entry.more, 0);
    let best = shortOf(recipes[0]);
    for (const recipe of recipes.slice(1)) {
      const short = shortOf(recipe);
      if (total(short) < total(best)) best = short;
    }
    message = `I cannot make ${name} because I need: ${best.map((entry) => `${entry.more} more ${mcData.items[entry.id].name}`).join(", ")}`;
  }
  bot.chat(message);
  return message;
}
