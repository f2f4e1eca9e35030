skill({
  category: "craft",
  description: "Crafts a piston at a crafting table from 3 planks, 4 cobblestone, 1 iron ingot " +
    "and 1 redstone dust, smelting, mining and crafting whatever is missing first. Yields 1 " +
    "piston.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "cobblestone", count: 4, via: "mineCobblestone" },
    { item: "iron_ingot", count: 1, via: "smeltAllRawIron" },
    { item: "redstone", count: 1, via: "mineRedstoneOre" },
    { item: "*_planks", count: 3, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "piston" }],
});
async function craftPiston(bot) {
  return (await gatherRequirements(bot, craftPiston)) && (await craftItem(bot, "piston", 1));
}
