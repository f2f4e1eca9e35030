// `bot.pvp` (mineflayer-pvp): follow an entity and hit it whenever the weapon is ready, until
// it dies, is gone, or `stop()` is called; then 'stoppedAttacking' is emitted.
const COOLDOWN_TICKS = 12; // a sword's attack speed, 1.6 a second
const REACH = 3;

export function inject(bot, _ops, { goals: { GoalNear } }) {
  let target = null;
  let attacks = 0; // which attack() call is current

  const finish = () => {
    target = null;
    bot.emit("stoppedAttacking");
  };

  bot.pvp = {
    get target() {
      return target;
    },
    /** Attacks until the target dies or leaves; resolves when the attack stops. */
    async attack(entity) {
      if (!entity || typeof entity.id !== "number") throw new TypeError("bot.pvp.attack expects an entity");
      const mine = ++attacks;
      target = entity;
      let dead = false;
      const onDead = (died) => {
        if (died.id === entity.id) dead = true;
      };
      bot.on("entityDead", onDead);
      try {
        while (attacks === mine && !dead) {
          const live = bot.entities[entity.id];
          if (!live) break;
          if (live.position.distanceTo(bot.entity.position) > REACH) {
            const { x, y, z } = live.position.floored();
            await bot.pathfinder.goto(new GoalNear(x, y, z, REACH - 1)).catch(() => {});
          }
          await bot.attack(live).catch(() => {}); // out of reach: the next round walks closer
          await bot.waitForTicks(COOLDOWN_TICKS);
        }
      } finally {
        bot.removeListener("entityDead", onDead);
        if (attacks === mine) finish();
      }
    },
    stop() {
      if (target === null) return;
      attacks += 1;
      finish();
    },
  };
}
