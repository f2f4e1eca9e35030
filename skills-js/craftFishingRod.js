skill({
  category: "craft",
  description: "Crafts a fishing rod at a crafting table from 3 sticks and 2 string, hunting and " +
    "crafting whatever is missing first. Yields 1 fishing_rod.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "string", count: 2, via: "killOneSpider" },
    { item: "stick", count: 3, via: "craftSticks" },
  ],
  yields: [{ item: "fishing_rod" }],
});
async function craftFishingRod(bot) {
  return (await gatherRequirements(bot, craftFishingRod)) && (await craftItem(bot, "fishing_rod", 1));
}
