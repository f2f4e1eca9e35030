skill({
  category: "craft",
  description: "Crafts a bow at a crafting table from 3 sticks and 3 string, hunting and " +
    "crafting whatever is missing first. Yields 1 bow.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "string", count: 3, via: "killOneSpider" },
    { item: "stick", count: 3, via: "craftSticks" },
  ],
  yields: [{ item: "bow" }],
});
async function craftBow(bot) {
  return (await gatherRequirements(bot, craftBow)) && (await craftItem(bot, "bow", 1));
}
