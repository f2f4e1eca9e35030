skill({
  category: "cook",
  description: "Cooks one raw porkchop into cooked_porkchop in a furnace with coal, killing a pig " +
    "for the porkchop when there is none, mining coal and crafting a furnace when missing. " +
    "Yields 1 cooked_porkchop.",
  requires: [
    { item: "porkchop", via: "killOnePig" },
    { item: "coal", via: "mineCoalOre", per: 8 },
    { item: "furnace", via: "craftFurnace", keep: true },
  ],
  yields: [{ item: "cooked_porkchop" }],
});
async function cookPorkchop(bot) {
  return (await gatherRequirements(bot, cookPorkchop)) && (await cookFood(bot, "porkchop", 1)) === 1;
}
