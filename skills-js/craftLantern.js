skill({
  category: "craft",
  description: "Crafts a lantern at a crafting table from 8 iron nuggets and 1 torch, crafting " +
    "whatever is missing first. Yields 1 lantern.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "iron_nugget", count: 8, via: "craftIronNuggets" },
    { item: "torch", count: 1, via: "craftTorches" },
  ],
  yields: [{ item: "lantern" }],
});
async function craftLantern(bot) {
  return (await gatherRequirements(bot, craftLantern)) && (await craftItem(bot, "lantern", 1));
}
