skill({
  category: "place",
  description: "Places a chest on free ground next to the bot, crafting one first (from 8 " +
    "planks) when none is carried. Returns the placed chest block, or null.",
  requires: [{ item: "chest", via: "craftChest" }],
});
async function placeChest(bot) {
  if (!(await gatherRequirements(bot, placeChest))) return null;
  const block = await placeItem(bot, "chest", await findSuitablePosition(bot));
  if (block?.name === "chest") {
    bot.chat("I placed chest");
    return block;
  }
  return null;
}
