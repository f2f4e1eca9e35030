skill({
  category: "primitive",
  description: "Mines `count` blocks of any of `names`, exploring when none is within 32 " +
    "blocks: down (digging) while the bot is above y `below` and the way down goes on (bedrock " +
    "or a shallower world stops it; where the way down is shut, it steps aside and tries " +
    "again), otherwise sideways, up to a minute each time. Chats what it mined once at the end; returns how many it mined.",
});
async function exploreAndMine(bot, names, count = 1, below = Infinity) {
  const ids = names.map((name) => {
    const block = mcData.blocksByName[name];
    if (!block) throw new Error(`exploreAndMine: no block named ${name}`);
    return block.id;
  });
  const directions = [new Vec3(1, 0, 0), new Vec3(0, 0, 1), new Vec3(-1, 0, 0), new Vec3(0, 0, -1)];
  const minedNames = new Set();
  let mined = 0;
  // Down to `below` first, unless the way down stops at the floor (bedrock, or the bottom of
  // a world shallower than vanilla's): then across, from wherever that is. On real terrain
  // the way down can be shut where the bot stands (lava or water below, a cave floor the
  // pathfinder finds no way through): it steps aside and tries again, a few times.
  let floor = false;
  let blocked = 0;
  let misses = 0;
  // Blocks that collecting left where they were (a log up a slope or behind leaves that the
  // pathfinder found no way to): looked past from then on, so the bot goes on to others or
  // explores, instead of trying the same ones again.
  const unreachable = new Set();
  const key = (position) => `${position.x},${position.y},${position.z}`;
  const reachable = (wanted) => bot.findBlocks({ matching: ids, maxDistance: 32, count: wanted + unreachable.size })
    .filter((position) => !unreachable.has(key(position))).slice(0, wanted);
  const find = () => reachable(1)[0] ?? null;
  for (let attempt = 0; mined < count && attempt < count + 4; attempt++) {
    const startY = bot.entity.position.y;
    const down = startY > below && !floor;
    const direction = down ? new Vec3(0, -1, 0) : directions[attempt % directions.length];
    let found = await exploreUntil(bot, direction, 60, find);
    if (!found && down && bot.entity.position.y > startY - 2) {
      const under = bot.blockAt(bot.entity.position.offset(0, -1, 0));
      if (under?.name === "bedrock" || startY <= bot.game.minY + 5 || ++blocked > 3) {
        floor = true;
      } else {
        found = await exploreUntil(bot, directions[blocked % directions.length], 10, find);
        attempt--; // stepping aside is not an attempt of its own
      }
    }
    // A minute of digging down is some 80 blocks: vanilla's deep ores are further below the
    // surface than that, so a miss on the way down is not the end. Across, a miss turns to the
    // next direction, until all four have come up empty in a row (water or a cliff can shut
    // one way and not the others).
    if (!found) {
      if (!down && ++misses >= directions.length) break;
      continue;
    }
    misses = 0;
    const targets = reachable(count - mined).map((p) => bot.blockAt(p));
    targets.forEach((block) => minedNames.add(block.name));
    mined += await bot.collectBlock.collect(targets, { ignoreNoPath: true });
    for (const block of targets) {
      if (bot.blockAt(block.position)?.name === block.name) unreachable.add(key(block.position));
    }
  }
  const label = minedNames.size > 0 ? [...minedNames].join(" and ") : names.slice(0, 3).join(" or ");
  if (mined === 0) {
    bot.chat(`No ${label} nearby, please explore first`);
  } else if (mined < count) {
    bot.chat(`I could only mine ${mined} of ${count} ${label}`);
  } else {
    bot.chat(`I mined ${mined} ${label}`);
  }
  return mined;
}
