// Fishing, built on `activateItem` and the entities in view: Mineflayer's `bot.fish`.

export function inject(bot) {
  /**
   * Casts the fishing rod held, waits for a bite on the bobber, reels in and resolves once
   * the catch is in the inventory, as Mineflayer's `fish()` does (no time limit of its own).
   */
  bot.fish = async () => {
    if (bot.heldItem?.name !== "fishing_rod") throw new Error("cannot fish: the bot holds no fishing_rod");
    const own = () => bot.nearestEntity((entity) => entity.name === "fishing_bobber" &&
      entity.position.distanceTo(bot.entity.position) < FISHING_RANGE);
    const carried = () => bot.inventory.items().reduce((sum, item) => sum + item.count, 0);
    const before = carried();
    await bot.activateItem();
    let bobber = own();
    for (let tick = 0; tick < CAST_TICKS && !bobber; tick++) {
      await bot.waitForTicks(1);
      bobber = own();
    }
    if (!bobber) throw new Error("cannot fish: the cast bobber never appeared (is there water in front?)");
    while (!bobber.biting) {
      await bot.waitForTicks(1);
      bobber = own();
      if (!bobber) throw new Error("fishing stopped: the bobber is gone");
    }
    await bot.activateItem();
    for (let tick = 0; tick < CATCH_TICKS; tick++) {
      if (carried() > before) return;
      await bot.waitForTicks(1);
    }
    throw new Error("reeled in, but no catch reached the inventory");
  };
}

// A bobber lands within a rod's cast of the bot, within two seconds; the catch flies back in
// under two seconds more.
const FISHING_RANGE = 32;
const CAST_TICKS = 40;
const CATCH_TICKS = 60;
