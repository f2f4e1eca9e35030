skill({
  category: "craft",
  description: "Crafts a hopper at a crafting table from 5 iron ingots and 1 chest, smelting, " +
    "mining and crafting whatever is missing first. Yields 1 hopper.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "chest", count: 1, via: "craftChest" },
    { item: "iron_ingot", count: 5, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "hopper" }],
});
async function craftHopper(bot) {
  return (await gatherRequirements(bot, craftHopper)) && (await craftItem(bot, "hopper", 1));
}
