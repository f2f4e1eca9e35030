skill({
  category: "craft",
  description: "Crafts 9 iron nuggets from 1 iron ingot, smelting and mining whatever is missing " +
    "first. Yields 9 iron_nugget.",
  requires: [
    { item: "iron_ingot", count: 1, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "iron_nugget", count: 9 }],
});
async function craftIronNuggets(bot) {
  return (await gatherRequirements(bot, craftIronNuggets)) && (await craftItem(bot, "iron_nugget", 9));
}
