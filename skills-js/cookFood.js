skill({
  category: "primitive",
  description: "Cooks `count` raw food (beef, porkchop, chicken, mutton, rabbit, cod, salmon, " +
    "potato or kelp) of `type`, or of whatever raw food is carried, in a furnace with coal " +
    "(charcoal when there is no coal), through smeltItem. Chats \"I cooked N X\"; returns how " +
    "many it cooked.",
});
async function cookFood(bot, type = null, count = 1) {
  const COOKED = {
    beef: "cooked_beef", porkchop: "cooked_porkchop", chicken: "cooked_chicken", mutton: "cooked_mutton",
    rabbit: "cooked_rabbit", cod: "cooked_cod", salmon: "cooked_salmon", potato: "baked_potato", kelp: "dried_kelp",
  };
  let raw = type;
  if (raw !== null && !COOKED[raw]) {
    bot.chat(`I cannot cook ${raw}: it is not raw food (${Object.keys(COOKED).join(", ")})`);
    return 0;
  }
  if (raw === null) {
    // The raw food carried in the largest amount.
    raw = Object.keys(COOKED)
      .filter((name) => bot.inventory.count(name) > 0)
      .sort((a, b) => bot.inventory.count(b) - bot.inventory.count(a))[0] ?? null;
    if (raw === null) {
      bot.chat(`I have no raw food to cook (${Object.keys(COOKED).join(", ")})`);
      return 0;
    }
  }
  const have = bot.inventory.count(raw);
  if (have === 0) {
    bot.chat(`I cannot cook ${raw} because I need: ${count} more ${raw}`);
    return 0;
  }
  if (have < count) bot.chat(`I have only ${have} ${raw}, so I cook those`);
  const amount = Math.min(count, have);
  const fuelNeeded = Math.ceil(amount / 8);
  const fuel = bot.inventory.count("coal") < fuelNeeded && bot.inventory.count("charcoal") >= fuelNeeded ? "charcoal" : "coal";
  const cooked = await smeltItem(bot, raw, fuel, amount);
  if (cooked > 0) bot.chat(`I cooked ${cooked} ${raw}`);
  return cooked;
}
