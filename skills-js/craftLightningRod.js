skill({
  category: "craft",
  description: "Crafts a lightning rod at a crafting table from 3 copper ingots, smelting, " +
    "mining and crafting whatever is missing first. Yields 1 lightning_rod.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "copper_ingot", count: 3, via: "smeltAllRawCopper" },
  ],
  yields: [{ item: "lightning_rod" }],
});
async function craftLightningRod(bot) {
  return (await gatherRequirements(bot, craftLightningRod)) && (await craftItem(bot, "lightning_rod", 1));
}
