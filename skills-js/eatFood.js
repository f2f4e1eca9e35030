skill({
  category: "primitive",
  description: "Eats one food item: `type` when given, otherwise the most nourishing food " +
    "carried (poisonous food never, rotten flesh and golden apples only when nothing else is " +
    "left). Chats \"I ate X\" and returns true; returns false, saying why, when there is no " +
    "food or the bot is not hungry.",
});
async function eatFood(bot, type = null) {
  // Never picked by itself: they poison, or are no food at all.
  const NEVER = ["pufferfish", "spider_eye", "poisonous_potato", "suspicious_stew"];
  const LAST_RESORT = ["rotten_flesh", "chorus_fruit", "golden_apple", "enchanted_golden_apple"];
  const foodOf = (name) => (name.endsWith("_bucket") ? null : bot.registry.foodsByName[name] ?? null);
  let food;
  if (type !== null) {
    if (!mcData.itemsByName[type]) throw new Error(`eatFood: no item named ${type}`);
    if (!foodOf(type)) {
      bot.chat(`I cannot eat ${type}: it is not food`);
      return false;
    }
    food = bot.inventory.findInventoryItem(type);
    if (!food) {
      bot.chat(`I cannot eat ${type} because I need: 1 more ${type}`);
      return false;
    }
  } else {
    const score = (item) => (LAST_RESORT.includes(item.name) ? 0 : 100) +
      foodOf(item.name).foodPoints + foodOf(item.name).saturation / 100;
    food = bot.inventory.items()
      .filter((item) => foodOf(item.name) && !NEVER.includes(item.name))
      .sort((a, b) => score(b) - score(a))[0];
    if (!food) {
      bot.chat("I have no food to eat");
      return false;
    }
  }
  if (bot.food >= 20) {
    bot.chat(`I am not hungry, so I cannot eat ${food.name}`);
    return false;
  }
  await bot.equip(food, "hand");
  try {
    await bot.consume();
  } catch (err) {
    bot.chat(`I could not eat ${food.name}: ${err.message}`);
    return false;
  }
  bot.chat(`I ate ${food.name}`);
  return true;
}
