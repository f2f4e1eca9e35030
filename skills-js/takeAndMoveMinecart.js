skill({
  category: "other",
  description: "Puts a minecart on a rail (placing a rail when none is near), gets in, " +
    "drives it forward a little, gets out, then breaks the cart and picks it up again. " +
    "Crafts rails and a minecart first when missing. Returns true when the cart moved and " +
    "is back in the inventory.",
  requires: [
    { item: "rail", via: "craftRails" },
    { item: "minecart", via: "craftMinecart" },
  ],
});
async function takeAndMoveMinecart(bot) {
  if (!(await gatherRequirements(bot, takeAndMoveMinecart))) return false;
  const cart = await placeMinecartOnRail(bot);
  if (!cart) return false;
  const start = cart.position.clone();
  const live = () => bot.entities[cart.id] ?? null;
  await bot.activateEntity(cart); // right-clicking a minecart gets in
  await bot.waitForTicks(10);
  for (let push = 0; push < 20; push++) {
    await bot.moveVehicle(0, 1);
    await bot.waitForTicks(2);
  }
  await bot.moveVehicle(0, 0);
  await bot.dismount();
  await bot.waitForTicks(10);
  let last = live()?.position ?? start;
  const moved = last.distanceTo(start);
  // A minecart breaks after a few hits in a row.
  for (let hit = 0; hit < 40 && live(); hit++) {
    last = live().position;
    if (last.distanceTo(bot.entity.position) > 3) {
      await bot.pathfinder.goto(new GoalNear(last.x, last.y, last.z, 2)).catch(() => {});
    }
    await bot.attack(live());
    await bot.waitForTicks(5);
  }
  if (live()) {
    bot.chat("I could not break the minecart");
    return false;
  }
  await bot.waitForTicks(10);
  await pickUpItems(bot, last, 4);
  const back = bot.inventory.count("minecart") > 0;
  bot.chat(`I rode the minecart ${moved.toFixed(1)} blocks and ${back ? "picked it up again" : "could not pick it up"}`);
  return moved > 0.5 && back;
}
