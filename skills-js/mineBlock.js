// Mines `count` blocks named `name` (e.g. "oak_log", "stone"), nearest first, walking to
// each one, digging it and picking up what it drops. Needs the block within 32 blocks;
// yields its drops. Reports progress and failures through chat.
async function mineBlock(bot, name, count = 1) {
  const PICKUP_TICKS = 40;
  const totalItems = () => bot.inventory.items().reduce((total, item) => total + item.count, 0);
  let mined = 0;
  while (mined < count) {
    const block = bot.findBlock({ matching: name, maxDistance: 32 });
    if (!block) {
      bot.chat(`No ${name} nearby, please explore first`);
      break;
    }
    const { x, y, z } = block.position;
    await bot.pathfinder.goto(new GoalGetToBlock(x, y, z));
    const itemsBefore = totalItems();
    await bot.dig(block);
    mined += 1;
    // The drop lands in the dug cell: step into it and wait for the pickup.
    await bot.pathfinder.goto(new GoalBlock(x, y, z)).catch(() => {});
    for (let tick = 0; tick < PICKUP_TICKS && totalItems() <= itemsBefore; tick++) {
      await bot.waitForTicks(1);
    }
  }
  if (mined > 0) {
    bot.chat(`I mined ${mined} ${name}`);
  }
  return mined;
}

