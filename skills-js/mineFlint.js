skill({
  category: "mine",
  description: "Digs gravel (with a shovel when carried) until one flint drops, at most 20 " +
    "digs: gravel within 32 blocks, else the gravel it dug, placed again beside the bot, " +
    "else it explores for more. Needs nothing; yields 1 flint.",
  yields: [{ item: "flint" }],
});
async function mineFlint(bot) {
  const GRAVEL = mcData.blocksByName.gravel.id;
  const start = bot.inventory.count("flint");
  const found = () => bot.findBlock({ matching: GRAVEL, maxDistance: 32 });
  const directions = [new Vec3(1, 0, 0), new Vec3(0, 0, 1), new Vec3(-1, 0, 0), new Vec3(0, 0, -1)];
  let explored = 0;
  let digs = 0;
  while (digs < 20 && bot.inventory.count("flint") <= start) {
    let block = found();
    if (!block && bot.inventory.count("gravel") > 0) {
      // Gravel mostly drops itself: put it down again and dig it once more.
      block = await placeItem(bot, "gravel", await findSuitablePosition(bot));
    }
    if (!block && explored < 2) {
      explored += 1;
      block = await exploreUntil(bot, directions[Math.floor(Math.random() * directions.length)], 60, found);
    }
    if (!block) break;
    if (block.name !== "gravel") {
      // Placed gravel may fall onto the block below before it is dug; look again.
      await bot.waitForTicks(5);
      if (!found()) break;
      continue;
    }
    const mined = await mineBlock(bot, "gravel", 1);
    if (mined === 0) break;
    digs += 1;
  }
  const got = bot.inventory.count("flint") - start;
  if (got > 0) {
    bot.chat(`I mined ${got} flint`);
  } else if (digs === 0) {
    bot.chat("No gravel nearby, please explore first");
  } else {
    bot.chat(`I dug ${digs} gravel but no flint dropped`);
  }
  return got > 0;
}
