skill({
  category: "make",
  description: "Crafts 1 bread at a crafting table from 3 wheat, harvesting ripe wheat and " +
    "making a crafting table first when missing. Yields 1 bread.",
  requires: [
    { item: "wheat", count: 3, via: "collectWheat" },
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
  ],
  yields: [{ item: "bread" }],
});
async function makeBread(bot) {
  return (await gatherRequirements(bot, makeBread)) && (await craftItem(bot, "bread", 1));
}
