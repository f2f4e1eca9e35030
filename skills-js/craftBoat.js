skill({
  category: "craft",
  description: "Crafts a boat at a crafting table from 5 planks of one wood, for the wood the " +
    "bot carries 5 planks of (oak planks give an oak_boat, birch planks a birch_boat), crafting " +
    "planks and a table first when missing. Yields 1 boat (*_boat).",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "*_planks", count: 5, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "*_boat" }],
});
async function craftBoat(bot) {
  if (!(await gatherRequirements(bot, craftBoat))) return false;
  // A boat takes 5 planks of its own wood. Crimson and warped planks make no boat; bamboo
  // planks make a raft, which is not a *_boat.
  const boatOf = (planks) => planks.replace(/_planks$/, "_boat");
  let best = null;
  for (const item of bot.inventory.items()) {
    if (!item.name.endsWith("_planks") || !mcData.itemsByName[boatOf(item.name)]) continue;
    const count = bot.inventory.count(item.name);
    if (!best || count > best.count) best = { name: item.name, count };
  }
  if (!best) {
    bot.chat("I cannot make oak_boat because I need: 5 more oak_planks");
    return false;
  }
  if (best.count < 5) {
    const short = 5 - best.count;
    bot.chat(`I cannot make ${boatOf(best.name)} because I need: ${short} more ${best.name}`);
    return false;
  }
  return await craftItem(bot, boatOf(best.name), 1);
}
