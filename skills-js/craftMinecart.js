skill({
  category: "craft",
  description: "Crafts a minecart at a crafting table from 5 iron ingots, smelting, mining and " +
    "crafting whatever is missing first. Yields 1 minecart.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 5, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "minecart" }],
});
async function craftMinecart(bot) {
  return (await gatherRequirements(bot, craftMinecart)) && (await craftItem(bot, "minecart", 1));
}
