skill({
  category: "craft",
  description: "Crafts 3 ladders at a crafting table from 7 sticks, crafting whatever is missing " +
    "first. Yields 3 ladder.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "stick", count: 7, via: "craftSticks" },
  ],
  yields: [{ item: "ladder", count: 3 }],
});
async function craftLadders(bot) {
  return (await gatherRequirements(bot, craftLadders)) && (await craftItem(bot, "ladder", 3));
}
