skill({
  category: "primitive",
  description: "How many planks of any wood type (every *_planks) the inventory holds. " +
    "Returns the count.",
});
function getPlanksCount(bot) {
  return countItems(bot, "*_planks");
}
