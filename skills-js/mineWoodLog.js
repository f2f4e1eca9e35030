skill({
  category: "mine",
  description: "Mines `count` logs of any wood type, nearest first, looking further afield " +
    "when no tree is within 32 blocks. Needs nothing; yields logs.",
  yields: [{ item: "*_log" }],
  batch: true,
});
async function mineWoodLog(bot, count = 1) {
  const LOGS = ["oak_log", "birch_log", "spruce_log", "jungle_log", "acacia_log", "dark_oak_log",
    "mangrove_log", "cherry_log", "pale_oak_log"];
  return await exploreAndMine(bot, LOGS, count);
}
