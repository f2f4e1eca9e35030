skill({
  category: "primitive",
  description: "Digs blocks until the inventory holds `count` more of `item` (a name, or a " +
    "list of names that all count): blocks within 32 that `matching` accepts (block names, " +
    "or a predicate over blocks such as a ripe-crop test), nearest first, picking up the " +
    "drops; explores sideways when none is near. Options: `pick(block)` (dig another block " +
    "of the same plant instead, or skip it with null), `rank(block)` (lower first), " +
    "`stalk` (a plant growing in stalks: dig the second block of each so the bottom one " +
    "regrows, a one-block stalk last), `maxDigs`, `explore` (tries, each in another " +
    "direction), `radius` (of the pickup), " +
    "`label` (what is looked for), `itemLabel` (what is collected). Chats \"I collected N " +
    "X\"; returns how many it gained.",
});
async function harvestBlocks(bot, item, count = 1, matching, options = {}) {
  const items = Array.isArray(item) ? item : [item];
  const sameBelow = (block) => bot.blockAt(block.position.offset(0, -1, 0))?.name === block.name;
  const secondOfStalk = (block) => {
    if (sameBelow(block)) return null;
    const above = bot.blockAt(block.position.offset(0, 1, 0));
    return above?.name === block.name ? above : block;
  };
  const {
    stalk = false,
    itemLabel = items.join(" or "),
    label = itemLabel,
    pick = stalk ? secondOfStalk : (block) => block,
    rank = stalk ? (block) => (sameBelow(block) ? 0 : 1) : () => 0,
    maxDigs = 3 * count + 5,
    explore = 2,
    radius = 4,
  } = options;
  const names = typeof matching === "function" ? null : (Array.isArray(matching) ? matching : [matching]);
  for (const name of names ?? []) {
    if (!mcData.blocksByName[name]) throw new Error(`harvestBlocks: no block named ${name}`);
  }
  const accepts = names ? names.map((name) => mcData.blocksByName[name].id) : matching;
  const total = () => items.reduce((sum, name) => sum + bot.inventory.count(name), 0);
  const start = total();
  const gained = () => total() - start;
  const failed = new Set();
  const candidates = () => bot.findBlocks({ matching: accepts, maxDistance: 32, count: 64 })
    .map((position) => bot.blockAt(position))
    .filter((block) => block && (names ? names.includes(block.name) : matching(block)))
    .map((block) => pick(block))
    .filter((block) => block && !failed.has(block.position.toString()))
    .map((block, order) => ({ block, order, rank: rank(block) }))
    .sort((a, b) => a.rank - b.rank || a.order - b.order)
    .map(({ block }) => block);
  const directions = [new Vec3(1, 0, 0), new Vec3(1, 0, 1), new Vec3(0, 0, 1), new Vec3(-1, 0, 1),
    new Vec3(-1, 0, 0), new Vec3(-1, 0, -1), new Vec3(0, 0, -1), new Vec3(1, 0, -1)];
  // Each exploration heads a different way: crops grow in one chunk of four, and a second
  // walk along the same line would search the same strip again.
  for (let i = directions.length - 1; i > 0; i--) {
    const j = Math.floor(Math.random() * (i + 1));
    [directions[i], directions[j]] = [directions[j], directions[i]];
  }
  let digs = 0;
  let explored = 0;
  while (gained() < count && digs < maxDigs) {
    const [target] = candidates();
    if (!target) {
      if (explored >= explore) break;
      const direction = directions[explored % directions.length];
      explored += 1;
      await exploreUntil(bot, direction, 60, () => candidates().length > 0 || null);
      continue;
    }
    digs += 1;
    if (!(await digAndPickUp(bot, target, radius))) failed.add(target.position.toString());
  }
  const got = Math.max(gained(), 0);
  if (got === 0 && digs === 0) {
    bot.chat(`No ${label} nearby, please explore first`);
  } else if (got < count) {
    bot.chat(`I could only collect ${got} of ${count} ${itemLabel}`);
  } else {
    bot.chat(`I collected ${got} ${itemLabel}`);
  }
  return got;
}
