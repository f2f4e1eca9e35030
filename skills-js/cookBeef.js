skill({
  category: "cook",
  description: "Cooks one raw beef into cooked_beef in a furnace with coal, killing a cow " +
    "for the beef when there is none, mining coal and crafting a furnace when missing. " +
    "Yields 1 cooked_beef.",
  requires: [
    { item: "beef", via: "killOneCow" },
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "cooked_beef" }],
});
async function cookBeef(bot) {
  return (await gatherRequirements(bot, cookBeef)) && (await cookFood(bot, "beef", 1)) === 1;
}
