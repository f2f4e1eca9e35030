skill({
  category: "primitive",
  description: "Smelts `count` of `itemName` with `fuelName` in a furnace within 32 blocks, " +
    "or in the one from the inventory, placed beside the bot and taken back afterwards (with " +
    "a pickaxe; without one it stays placed). " +
    "Waits for the furnace and takes the output. Chats why it cannot (no furnace, not " +
    "enough items or fuel); returns how many it smelted.",
});
async function smeltItem(bot, itemName, fuelName, count = 1) {
  for (const name of [itemName, fuelName]) {
    if (!mcData.itemsByName[name]) throw new Error(`smeltItem: no item named ${name}`);
  }
  if (bot.inventory.count(itemName) < count) {
    bot.chat(`I cannot smelt ${count} ${itemName}: I have ${bot.inventory.count(itemName)}`);
    return 0;
  }
  const fuelNeeded = Math.ceil(count / 8);
  if (bot.inventory.count(fuelName) < fuelNeeded) {
    bot.chat(`I cannot smelt ${itemName} because I need: ${fuelNeeded - bot.inventory.count(fuelName)} more ${fuelName}`);
    return 0;
  }
  let block = bot.findBlock({ matching: mcData.blocksByName.furnace.id, maxDistance: 32 });
  let placed = false;
  if (!block && bot.inventory.count("furnace") > 0) {
    block = await placeItem(bot, "furnace", await findSuitablePosition(bot));
    placed = Boolean(block);
  }
  if (!block) {
    bot.chat(`I cannot smelt ${itemName} because I need: a furnace`);
    return 0;
  }
  try {
    await bot.pathfinder.goto(new GoalNear(block.position.x, block.position.y, block.position.z, 3));
    const furnace = await bot.openFurnace(block);
    await furnace.putFuel(mcData.itemsByName[fuelName].id, null, fuelNeeded);
    await furnace.putInput(mcData.itemsByName[itemName].id, null, count);
    let smelted = 0;
    // Vanilla smelts one item in 200 ticks; allow for a slow server.
    for (let waited = 0; smelted < count && waited < count * 300 + 100; waited += 20) {
      await bot.waitForTicks(20);
      if (furnace.outputItem()) smelted += (await furnace.takeOutput()).count;
    }
    furnace.close();
    bot.chat(smelted < count ? `I could only smelt ${smelted} of ${count} ${itemName}` : `I smelted ${smelted} ${itemName}`);
    return smelted;
  } finally {
    // A furnace dug without a pickaxe drops nothing: without one it stays where it is.
    if (placed && countItems(bot, "*_pickaxe") > 0) await bot.collectBlock.collect(bot.blockAt(block.position));
  }
}
