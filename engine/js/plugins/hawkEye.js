// `bot.hawkEye`, as mineflayer-hawkeye has it: shoots a bow at an entity until it is gone or
// `stop()` is called, aiming above it for the arrow's drop, then emits `auto_shot_stopped`.
// `autoAttack` returns at once; the returned promise settles when the shooting ends.
// The aim follows vanilla's arrow motion at full draw: 3 blocks a tick, drag 0.99, gravity
// 0.05 a tick.
const DRAW_TICKS = 20;
const CROSSBOW_CHARGE_TICKS = 26;
const SPEED = 3;
const DRAG = 0.99;
const GRAVITY = 0.05;
const EYE_HEIGHT = 1.62;
const FLIGHT_TICKS = 100;
const BETWEEN_SHOTS_TICKS = 5;

export function inject(bot, ops, { Vec3 }) {
  let shooting = null;

  /** The height of an arrow shot from `eyes` towards `aim` once it has flown `distance` across. */
  const heightAt = (eyes, aim, distance) => {
    let velocity = aim.minus(eyes).normalize().scaled(SPEED);
    let position = eyes.clone();
    for (let tick = 0; tick < FLIGHT_TICKS; tick++) {
      const next = position.plus(velocity);
      const across = (p) => Math.hypot(p.x - eyes.x, p.z - eyes.z);
      if (across(next) >= distance) {
        const share = (distance - across(position)) / Math.max(1e-9, across(next) - across(position));
        return position.y + (next.y - position.y) * share;
      }
      position = next;
      velocity = velocity.scaled(DRAG).offset(0, -GRAVITY, 0);
    }
    return -Infinity;
  };

  /** The point above `target` to look at so that an arrow passes through it. */
  const aimPoint = (eyes, target) => {
    const distance = Math.hypot(target.x - eyes.x, target.z - eyes.z);
    let [low, high] = [0, Math.max(2, distance)];
    for (let i = 0; i < 40; i++) {
      const middle = (low + high) / 2;
      if (heightAt(eyes, target.offset(0, middle, 0), distance) < target.y) low = middle;
      else high = middle;
    }
    return target.offset(0, (low + high) / 2, 0);
  };

  const centre = (entity) => entity.position.offset(0, (entity.height ?? 1.8) / 2, 0);

  // Ends with `auto_shot_stopped (target, error)`: error is what stopped it early, if anything.
  async function shootAt(target, weapon, oneShot, run) {
    let failure;
    try {
      while (shooting === run) {
        const entity = bot.entities[target.id];
        if (!entity || bot.inventory.count("arrow") === 0) break;
        if (bot.heldItem?.name !== weapon) await bot.equip(weapon, "hand");
        const eyes = bot.entity.position.offset(0, EYE_HEIGHT, 0);
        await bot.lookAt(aimPoint(eyes, centre(entity)));
        await bot.activateItem();
        await bot.waitForTicks(weapon === "crossbow" ? CROSSBOW_CHARGE_TICKS : DRAW_TICKS);
        await bot.deactivateItem();
        // A loaded crossbow fires on the next use.
        if (weapon === "crossbow") await bot.activateItem();
        if (oneShot) break;
        await bot.waitForTicks(BETWEEN_SHOTS_TICKS);
      }
    } catch (err) {
      failure = err;
    } finally {
      if (shooting === run) shooting = null;
      bot.emit("auto_shot_stopped", target, failure);
    }
  }

  bot.hawkEye = {
    /** Starts shooting `target` with `weapon` ("bow"); returns at once, as hawkeye does. */
    autoAttack(target, weapon = "bow", oneShot = false) {
      if (!target || typeof target.id !== "number") throw new TypeError("bot.hawkEye.autoAttack expects an entity");
      if (!["bow", "crossbow"].includes(weapon)) throw new TypeError(`bot.hawkEye shoots a bow or a crossbow, not ${weapon}`);
      const run = {};
      shooting = run;
      return shootAt(target, weapon, oneShot, run);
    },
    oneShot(target, weapon = "bow") {
      return bot.hawkEye.autoAttack(target, weapon, true);
    },
    stop() {
      shooting = null;
    },
  };
}
