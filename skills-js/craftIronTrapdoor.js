skill({
  category: "craft",
  description: "Crafts an iron trapdoor from 4 iron ingots, smelting and mining whatever is " +
    "missing first. Yields 1 iron_trapdoor.",
  requires: [
    { item: "iron_ingot", count: 4, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "iron_trapdoor" }],
});
async function craftIronTrapdoor(bot) {
  return (await gatherRequirements(bot, craftIronTrapdoor)) && (await craftItem(bot, "iron_trapdoor", 1));
}
