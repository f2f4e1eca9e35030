skill({
  category: "primitive",
  description: "Mines `count` blocks of any of `names`, exploring when none is within 32 " +
    "blocks: down (digging) while the bot is above y `below`, otherwise sideways, up to a " +
    "minute each time. Returns how many it mined.",
});
async function exploreAndMine(bot, names, count = 1, below = Infinity) {
  const ids = names.map((name) => mcData.blocksByName[name].id);
  const directions = [new Vec3(1, 0, 0), new Vec3(0, 0, 1), new Vec3(-1, 0, 0), new Vec3(0, 0, -1)];
  let mined = 0;
  for (let attempt = 0; mined < count && attempt < count + 4; attempt++) {
    const direction = bot.entity.position.y > below ? new Vec3(0, -1, 0) : directions[attempt % directions.length];
    const found = await exploreUntil(bot, direction, 60, () => bot.findBlock({ matching: ids, maxDistance: 32 }));
    if (!found) break;
    mined += await mineBlock(bot, names, count - mined);
  }
  return mined;
}
