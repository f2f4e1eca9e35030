skill({
  category: "craft",
  description: "Crafts an empty bucket at a crafting table from 3 iron ingots, smelting, mining " +
    "and crafting whatever is missing first. Yields 1 bucket.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 3, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "bucket" }],
});
async function craftBucket(bot) {
  return (await gatherRequirements(bot, craftBucket)) && (await craftItem(bot, "bucket", 1));
}
