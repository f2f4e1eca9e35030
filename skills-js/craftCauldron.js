skill({
  category: "craft",
  description: "Crafts a cauldron at a crafting table from 7 iron ingots, smelting, mining and " +
    "crafting whatever is missing first. Yields 1 cauldron.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 7, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "cauldron" }],
});
async function craftCauldron(bot) {
  return (await gatherRequirements(bot, craftCauldron)) && (await craftItem(bot, "cauldron", 1));
}
