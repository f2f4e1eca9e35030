// Mines one log of any wood type, the nearest one. Needs a tree within 32 blocks; yields a log.
async function mineWoodLog(bot) {
  const LOGS = [
    "oak_log", "birch_log", "spruce_log", "jungle_log", "acacia_log",
    "dark_oak_log", "mangrove_log", "cherry_log", "pale_oak_log",
  ];
  const log = bot.findBlock({ matching: LOGS, maxDistance: 32 });
  if (!log) {
    bot.chat("No wood log nearby, please explore first");
    return 0;
  }
  return await mineBlock(bot, log.name, 1);
}
