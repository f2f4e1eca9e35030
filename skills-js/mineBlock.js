// Mines `count` blocks named `name` (e.g. "oak_log", "stone"), nearest first: walks next to
// each, digs it with the best tool at hand and picks up what it drops. Needs the blocks
// within 32 blocks; yields their drops. Reports progress and failures through chat.
async function mineBlock(bot, name, count = 1) {
  const blocks = bot.findBlocks({ matching: mcData.blocksByName[name]?.id ?? name, maxDistance: 32, count })
    .map((position) => bot.blockAt(position));
  if (blocks.length === 0) {
    bot.chat(`No ${name} nearby, please explore first`);
    return 0;
  }
  const mined = await bot.collectBlock.collect(blocks, { ignoreNoPath: true });
  if (mined < count) {
    bot.chat(`I could only mine ${mined} of ${count} ${name}`);
  } else {
    bot.chat(`I mined ${mined} ${name}`);
  }
  return mined;
}
