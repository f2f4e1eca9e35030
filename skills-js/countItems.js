skill({
  category: "primitive",
  description: "Counts the items in the inventory that match a pattern: a name (\"stick\"), " +
    "a glob with * (\"*_planks\") or a list of either (any of them). Returns the count.",
});
function countItems(bot, pattern) {
  return bot.inventory.items()
    .filter((item) => itemMatches(pattern, item.name))
    .reduce((sum, item) => sum + item.count, 0);
}
