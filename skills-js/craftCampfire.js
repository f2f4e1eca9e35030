skill({
  category: "craft",
  description: "Crafts a campfire at a crafting table from 3 sticks, 1 coal and 3 logs (or wood, " +
    "stems or hyphae, all of one kind), mining and crafting whatever is missing first. Yields 1 " +
    "campfire.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "coal", count: 1, via: "mineCoalOre" },
    { item: "stick", count: 3, via: "craftSticks" },
    { item: ["*_log", "*_wood", "*_hyphae", "crimson_stem", "warped_stem",
      "stripped_crimson_stem", "stripped_warped_stem"], count: 3, via: "mineWoodLog" },
  ],
  yields: [{ item: "campfire" }],
});
async function craftCampfire(bot) {
  return (await gatherRequirements(bot, craftCampfire)) && (await craftItem(bot, "campfire", 1));
}
