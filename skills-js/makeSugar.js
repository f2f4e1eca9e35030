skill({
  category: "make",
  description: "Crafts 1 sugar from 1 sugar cane, collecting the sugar cane first when there " +
    "is none. Yields 1 sugar.",
  requires: [{ item: "sugar_cane", via: "collectSugarCane" }],
  yields: [{ item: "sugar" }],
});
async function makeSugar(bot) {
  return (await gatherRequirements(bot, makeSugar)) && (await craftItem(bot, "sugar", 1));
}
