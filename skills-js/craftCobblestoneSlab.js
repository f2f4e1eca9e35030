skill({
  category: "craft",
  description: "Crafts 6 cobblestone slabs at a crafting table from 3 cobblestone, mining and " +
    "crafting whatever is missing first. Yields 6 cobblestone_slab.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "cobblestone", count: 3, via: "mineCobblestone" },
  ],
  yields: [{ item: "cobblestone_slab", count: 6 }],
});
async function craftCobblestoneSlab(bot) {
  return (await gatherRequirements(bot, craftCobblestoneSlab)) && (await craftItem(bot, "cobblestone_slab", 6));
}
