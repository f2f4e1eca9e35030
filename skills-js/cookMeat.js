skill({
  category: "cook",
  description: "Cooks one raw meat (beef, porkchop, mutton or chicken) in a furnace with coal: " +
    "raw meat carried first, otherwise the meat of the nearest cow, pig, sheep or chicken " +
    "(exploring when none is near, as each biome keeps its own animals), mining coal and " +
    "crafting a furnace when missing. Yields 1 cooked meat of whichever kind.",
  requires: [
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "cooked_beef" }, { item: "cooked_porkchop" }, { item: "cooked_mutton" },
    { item: "cooked_chicken" }],
});
async function cookMeat(bot) {
  const MEAT = { cow: "beef", pig: "porkchop", sheep: "mutton", chicken: "chicken" };
  const carried = () => Object.values(MEAT)
    .filter((meat) => bot.inventory.count(meat) > 0)
    .sort((a, b) => bot.inventory.count(b) - bot.inventory.count(a))[0];
  if (!carried()) {
    const animal = await findEntityOrExplore(bot, Object.keys(MEAT));
    if (!animal || !(await killMob(bot, animal.name, 300))) return false;
    if (!carried()) {
      bot.chat(`The ${animal.name} left no ${MEAT[animal.name]} I could pick up`);
      return false;
    }
  }
  return (await gatherRequirements(bot, cookMeat)) && (await cookFood(bot, carried(), 1)) === 1;
}
