skill({
  category: "place",
  description: "Places a rail on solid ground next to the bot, crafting rails first (16 from " +
    "6 iron ingots and a stick) when none is carried. Returns the placed rail block, or null.",
  requires: [{ item: "rail", via: "craftRails" }],
});
async function placeRail(bot) {
  if (!(await gatherRequirements(bot, placeRail))) return null;
  const block = await placeItem(bot, "rail", await findSuitablePosition(bot));
  if (block?.name === "rail") {
    bot.chat("I placed rail");
    return block;
  }
  return null;
}
