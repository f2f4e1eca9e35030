skill({
  category: "craft",
  description: "Crafts a spyglass at a crafting table from 1 amethyst shard and 2 copper ingots, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 spyglass.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "amethyst_shard", count: 1, via: "mineAmethystCluster" },
    { item: "copper_ingot", count: 2, via: "smeltAllRawCopper" },
  ],
  yields: [{ item: "spyglass" }],
});
async function craftSpyglass(bot) {
  return (await gatherRequirements(bot, craftSpyglass)) && (await craftItem(bot, "spyglass", 1));
}
