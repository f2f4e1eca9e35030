skill({
  category: "craft",
  description: "Crafts 4 arrows at a crafting table from 1 flint, 1 stick and 1 feather, mining, " +
    "hunting and crafting whatever is missing first. Yields 4 arrow.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "flint", count: 1, via: "mineFlint" },
    { item: "feather", count: 1, via: "killOneChicken" },
    { item: "stick", count: 1, via: "craftSticks" },
  ],
  yields: [{ item: "arrow", count: 4 }],
});
async function craftArrow(bot) {
  return (await gatherRequirements(bot, craftArrow)) && (await craftItem(bot, "arrow", 4));
}
