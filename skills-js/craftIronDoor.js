skill({
  category: "craft",
  description: "Crafts 3 iron doors at a crafting table from 6 iron ingots, smelting, mining and " +
    "crafting whatever is missing first. Yields 3 iron_door.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 6, via: "smeltAllRawIron" },
  ],
  yields: [{ item: "iron_door", count: 3 }],
});
async function craftIronDoor(bot) {
  return (await gatherRequirements(bot, craftIronDoor)) && (await craftItem(bot, "iron_door", 3));
}
