skill({
  category: "craft",
  description: "Crafts an anvil at a crafting table from 3 iron blocks and 4 iron ingots, " +
    "smelting, mining and crafting whatever is missing first. Yields 1 anvil.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_block", count: 3, via: "craftIronBlock" },
    { item: "iron_ingot", count: 4, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "anvil" }],
});
async function craftAnvil(bot) {
  return (await gatherRequirements(bot, craftAnvil)) && (await craftItem(bot, "anvil", 1));
}
