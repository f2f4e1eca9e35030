skill({
  category: "primitive",
  description: "Places the block item `name` from the inventory at `position`, against a " +
    "solid neighbour, walking close first. Returns the placed block, or null after chatting " +
    "why it could not.",
});
async function placeItem(bot, name, position) {
  if (!mcData.itemsByName[name]) throw new Error(`placeItem: no item named ${name}`);
  if (!position) {
    bot.chat(`I cannot place ${name}: there is no free spot nearby`);
    return null;
  }
  const item = bot.inventory.findInventoryItem(name);
  if (!item) {
    bot.chat(`No ${name} in my inventory to place`);
    return null;
  }
  const target = new Vec3(position.x, position.y, position.z).floored();
  const faces = [[0, -1, 0], [0, 1, 0], [1, 0, 0], [-1, 0, 0], [0, 0, 1], [0, 0, -1]];
  for (const [x, y, z] of faces) {
    const against = bot.blockAt(target.offset(x, y, z));
    if (!against || ["air", "cave_air", "water", "lava"].includes(against.name)) continue;
    await bot.pathfinder.goto(new GoalNear(target.x, target.y, target.z, 3));
    await bot.equip(item, "hand");
    await bot.placeBlock(against, new Vec3(-x, -y, -z));
    return bot.blockAt(target);
  }
  bot.chat(`I cannot place ${name} at ${target}: nothing solid next to it`);
  return null;
}
