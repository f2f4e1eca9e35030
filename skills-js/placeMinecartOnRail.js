skill({
  category: "place",
  description: "Puts a minecart on a rail: uses a rail within 8 blocks or places one, then " +
    "uses the minecart on it and waits for the cart to appear. Crafts rails and a minecart " +
    "first when missing. Returns the minecart entity, or null.",
  requires: [
    { item: "rail", via: "craftRails" },
    { item: "minecart", via: "craftMinecart" },
  ],
});
async function placeMinecartOnRail(bot) {
  if (!(await gatherRequirements(bot, placeMinecartOnRail))) return null;
  const RAILS = ["rail", "powered_rail", "detector_rail", "activator_rail"].map((name) => mcData.blocksByName[name].id);
  let rail = bot.findBlock({ matching: RAILS, maxDistance: 8 });
  if (!rail) rail = await placeRail(bot);
  if (!rail) return null;
  const cartNear = () => bot.nearestEntity((entity) => entity.name === "minecart" &&
    entity.position.distanceTo(rail.position.offset(0.5, 0, 0.5)) < 1.5);
  const { x, y, z } = rail.position;
  await bot.pathfinder.goto(new GoalNear(x, y, z, 2)).catch(() => {});
  await bot.equip(bot.inventory.findInventoryItem("minecart"), "hand");
  await bot.lookAt(rail.position.offset(0.5, 0.1, 0.5));
  await bot.activateBlock(rail);
  for (let tick = 0; tick < 40 && !cartNear(); tick++) await bot.waitForTicks(1);
  const cart = cartNear();
  if (!cart) {
    bot.chat("I could not put the minecart on the rail");
    return null;
  }
  bot.chat("I placed minecart");
  return cart;
}
