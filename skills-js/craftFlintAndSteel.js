skill({
  category: "craft",
  description: "Crafts a flint and steel from 1 iron ingot and 1 flint, smelting and mining " +
    "whatever is missing first. Yields 1 flint_and_steel.",
  requires: [
    { item: "iron_ingot", count: 1, via: "smeltAllRawIron" },
    { item: "flint", count: 1, via: "mineFlint" },
  ],
  yields: [{ item: "flint_and_steel" }],
});
async function craftFlintAndSteel(bot) {
  return (await gatherRequirements(bot, craftFlintAndSteel)) && (await craftItem(bot, "flint_and_steel", 1));
}
