skill({
  category: "primitive",
  description: "How many logs of any wood type (every *_log, stripped ones included) the " +
    "inventory holds. Returns the count.",
});
function getLogsCount(bot) {
  return countItems(bot, "*_log");
}
