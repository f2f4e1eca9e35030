skill({
  category: "craft",
  description: "Crafts a shield at a crafting table from 6 planks and 1 iron ingot, smelting, " +
    "mining and crafting whatever is missing first. Yields 1 shield.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_ingot", count: 1, via: "smeltAllRawIron" },
    { item: "*_planks", count: 6, via: "craftWoodenPlanks" },
  ],
  yields: [{ item: "shield" }],
});
async function craftShield(bot) {
  return (await gatherRequirements(bot, craftShield)) && (await craftItem(bot, "shield", 1));
}
