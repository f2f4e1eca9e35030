skill({
  category: "craft",
  description: "Crafts a lever from 1 stick and 1 cobblestone, mining and crafting whatever is " +
    "missing first. Yields 1 lever.",
  requires: [
    { item: "cobblestone", count: 1, via: "mineCobblestone" },
    { item: "stick", count: 1, via: "craftSticks" },
  ],
  yields: [{ item: "lever" }],
});
async function craftLever(bot) {
  return (await gatherRequirements(bot, craftLever)) && (await craftItem(bot, "lever", 1));
}
