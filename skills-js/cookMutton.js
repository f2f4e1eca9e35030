skill({
  category: "cook",
  description: "Cooks one raw mutton into cooked_mutton in a furnace with coal, killing a sheep " +
    "for the mutton when there is none, mining coal and crafting a furnace when missing. " +
    "Yields 1 cooked_mutton.",
  requires: [
    { item: "mutton", via: "killOneSheep" },
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "cooked_mutton" }],
});
async function cookMutton(bot) {
  return (await gatherRequirements(bot, cookMutton)) && (await cookFood(bot, "mutton", 1)) === 1;
}
