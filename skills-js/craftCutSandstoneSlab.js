skill({
  category: "craft",
  description: "Crafts 6 cut sandstone slabs at a crafting table from 3 cut sandstone, crafting " +
    "whatever is missing first. Yields 6 cut_sandstone_slab.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "cut_sandstone", count: 3, via: "craftCutSandstone" },
  ],
  yields: [{ item: "cut_sandstone_slab", count: 6 }],
});
async function craftCutSandstoneSlab(bot) {
  return (await gatherRequirements(bot, craftCutSandstoneSlab)) && (await craftItem(bot, "cut_sandstone_slab", 6));
}
