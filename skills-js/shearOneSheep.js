skill({
  category: "other",
  description: "Shears one sheep within 48 blocks (exploring when none is near) and picks up " +
    "its wool, trying another sheep when one gives none (already sheared, or a lamb). Crafts " +
    "shears first when none are carried. Yields 1 to 3 wool, white_wool for a white sheep.",
  requires: [{ item: "shears", via: "craftShears", keep: true }],
  yields: [{ item: "white_wool" }],
});
async function shearOneSheep(bot) {
  if (!(await gatherRequirements(bot, shearOneSheep))) return false;
  const wool = () => countItems(bot, "*_wool");
  const before = wool();
  const tried = new Set();
  for (let attempt = 0; attempt < 3; attempt++) {
    const seen = await findEntityOrExplore(bot, "sheep", (entity) => !tried.has(entity.id));
    if (!seen) return false;
    tried.add(seen.id);
    const sheep = await getAnimal(bot, "sheep", seen.position);
    if (!sheep) continue;
    const shears = bot.inventory.findInventoryItem("shears");
    if (!shears) {
      bot.chat("I cannot shear a sheep because I need: 1 more shears");
      return false;
    }
    await bot.equip(shears, "hand");
    await bot.lookAt(sheep.position.offset(0, (sheep.height ?? 1) / 2, 0));
    try {
      await bot.activateEntity(sheep);
    } catch (err) {
      // Seen out of reach for a moment while its position updates: the next attempt may retry it.
      tried.delete(seen.id);
      await bot.waitForTicks(4);
      continue;
    }
    // The wool pops out of the sheep and can be picked up after 10 ticks.
    await bot.waitForTicks(15);
    await pickUpItems(bot, sheep.position, 5);
    if (wool() > before) {
      bot.chat(`I sheared a sheep and collected ${wool() - before} wool`);
      return true;
    }
  }
  bot.chat("I could not shear a sheep: the ones I tried gave no wool");
  return false;
}
