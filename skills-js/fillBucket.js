skill({
  category: "primitive",
  description: "Fills the empty bucket carried from the nearest `fluid` (\"water\" or " +
    "\"lava\") source block with air above it within 32 blocks, exploring when none is near: " +
    "walks within reach, looks at the source and uses the bucket (bot.activateItem). Tries " +
    "up to three sources. Returns true once the filled bucket is in the inventory.",
});
async function fillBucket(bot, fluid) {
  if (!["water", "lava"].includes(fluid)) throw new Error(`fillBucket: fluid must be water or lava, got ${fluid}`);
  const filled = `${fluid}_bucket`;
  const before = bot.inventory.count(filled);
  const tried = new Set();
  const isSource = (block) => block.name === fluid && block.getProperties().level === 0;
  const openAbove = (position) => ["air", "cave_air"].includes(bot.blockAt(position.offset(0, 1, 0))?.name);
  // A solid shore cell beside the source with room to stand: from there the bot looks down
  // into the source, and no shore plant (sugar cane, flowers) is in the way of the look.
  const shore = (source) => [[1, 0], [-1, 0], [0, 1], [0, -1]]
    .map(([dx, dz]) => source.offset(dx, 0, dz))
    .find((cell) => bot.blockAt(cell)?.boundingBox === "block" && openAbove(cell) && openAbove(cell.offset(0, 1, 0))) ?? null;
  const candidates = () => bot.findBlocks({ matching: isSource, maxDistance: 32, count: 64 })
    .filter((position) => openAbove(position) && !tried.has(position.toString()));
  const find = () => candidates().find(shore) ?? candidates()[0] ?? null;
  const directions = [new Vec3(1, 0, 0), new Vec3(0, 0, 1), new Vec3(-1, 0, 0), new Vec3(0, 0, -1)];
  for (let attempt = 0; attempt < 3; attempt++) {
    const bucket = bot.inventory.findInventoryItem("bucket");
    if (!bucket) {
      bot.chat(`I cannot collect ${filled} because I need: 1 more bucket`);
      return false;
    }
    let source = find();
    for (let explored = 0; !source && explored < 2; explored++) {
      source = await exploreUntil(bot, directions[Math.floor(Math.random() * directions.length)], 60, find);
    }
    if (!source) {
      bot.chat(`No ${fluid} source nearby, please explore first`);
      return false;
    }
    tried.add(source.toString());
    // On the shore beside it when there is such a cell, else within reach (the pathfinder
    // does not step into the fluid).
    const spot = shore(source);
    const goal = spot ? new GoalBlock(spot.x, spot.y + 1, spot.z) : new GoalNear(source.x, source.y + 1, source.z, 3);
    await bot.pathfinder.goto(goal).catch(() => {});
    await bot.equip(bucket, "hand");
    await bot.lookAt(source.offset(0.5, 0.85, 0.5));
    await bot.activateItem();
    for (let tick = 0; tick < 20 && bot.inventory.count(filled) <= before; tick++) await bot.waitForTicks(1);
    if (bot.inventory.count(filled) > before) {
      bot.chat(`I collected 1 ${filled}`);
      return true;
    }
  }
  bot.chat(`I could not fill a bucket with ${fluid}`);
  return false;
}
