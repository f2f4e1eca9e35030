skill({
  category: "primitive",
  description: "Mines `count` blocks named `name` (or any of a list of names), nearest first " +
    "within 32 blocks: walks next to each, digs it with the best tool at hand and picks up " +
    "what it drops. Chats \"No X nearby, please explore first\" when there is none; returns " +
    "how many it mined.",
});
async function mineBlock(bot, name, count = 1) {
  const names = Array.isArray(name) ? name : [name];
  const ids = names.map((each) => {
    const block = mcData.blocksByName[each];
    if (!block) throw new Error(`mineBlock: no block named ${each}`);
    return block.id;
  });
  const blocks = bot.findBlocks({ matching: ids, maxDistance: 32, count })
    .map((position) => bot.blockAt(position));
  if (blocks.length === 0) {
    bot.chat(`No ${names.length > 3 ? `${names.slice(0, 3).join(", ")} or similar` : names.join(" or ")} nearby, please explore first`);
    return 0;
  }
  const label = [...new Set(blocks.map((block) => block.name))].join(" and ");
  const mined = await bot.collectBlock.collect(blocks, { ignoreNoPath: true });
  if (mined < count) {
    bot.chat(`I could only mine ${mined} of ${count} ${label}`);
  } else {
    bot.chat(`I mined ${mined} ${label}`);
  }
  return mined;
}
