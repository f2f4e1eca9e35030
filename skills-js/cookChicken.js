skill({
  category: "cook",
  description: "Cooks one raw chicken into cooked_chicken in a furnace with coal, killing a chicken " +
    "for the chicken when there is none, mining coal and crafting a furnace when missing. " +
    "Yields 1 cooked_chicken.",
  requires: [
    { item: "chicken", via: "killOneChicken" },
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "cooked_chicken" }],
});
async function cookChicken(bot) {
  return (await gatherRequirements(bot, cookChicken)) && (await cookFood(bot, "chicken", 1)) === 1;
}
