// Hostile mobs that fight back, once the difficulty is above peaceful: each walks straight at
// the nearest survival player within 16 blocks and hits it once a second from 2 blocks away
// (skeletons come no closer than 8 blocks and shoot every two seconds from within 15, half of
// the shots hitting on easy, the arrow not drawn: its damage lands at once). Damage is
// vanilla's for the difficulty, less what the player's armor stops (vanilla's armor formula,
// no toughness); a hit mob is knocked back 1.2 blocks. Zombified piglins, neutral, join in once
// hit. No pathfinding (a wall stops nobody), no burning in daylight.
// The server starts on peaceful, so tests that summon mobs to kill them are not attacked;
// `/difficulty easy` (combatEnv sets it) lets them fight.
"use strict";
const { Vec3 } = require("vec3");

// Per mob: blocks a tick, and damage on easy, normal, hard.
const MELEE = {
  zombie: { speed: 0.23, damage: [2.5, 3, 4.5] },
  husk: { speed: 0.23, damage: [2.5, 3, 4.5] },
  drowned: { speed: 0.23, damage: [2.5, 3, 4.5] },
  zombified_piglin: { speed: 0.23, damage: [5, 8, 12], neutral: true },
  spider: { speed: 0.3, damage: [2, 2, 3] },
  cave_spider: { speed: 0.3, damage: [2, 2, 3] }
};
const RANGED = {
  skeleton: { keep: 8, speed: 0.25, damage: [2, 3, 4] },
  stray: { keep: 8, speed: 0.25, damage: [2, 3, 4] }
};
// Of a skeleton's shots, those that hit, on easy, normal, hard (vanilla's aim spreads less as
// the difficulty rises).
const SHOT_HITS = [0.5, 0.65, 0.8];
// Blocks a mob is pushed back when the player hits it.
const KNOCKBACK = 1.2;
const SIGHT = 16;
const REACH = 2;
const RANGE = 15;
const MELEE_TICKS = 20;
const SHOT_TICKS = 40;
// Armor points of each piece, as vanilla.
const ARMOR = {
  leather: [1, 3, 2, 1], chainmail: [2, 5, 4, 1], iron: [2, 6, 5, 2], golden: [2, 5, 3, 1],
  diamond: [3, 8, 6, 3], netherite: [3, 8, 6, 3], turtle: [2, 0, 0, 0]
};
const PIECES = ["helmet", "chestplate", "leggings", "boots"];

/** The armor points a player wears (inventory slots 5-8: head to feet). */
function armorPoints (player, registry) {
  let points = 0;
  PIECES.forEach((piece, i) => {
    const item = player.inventory.slots[5 + i];
    const name = item && registry.items[item.type]?.name;
    const material = name?.endsWith(`_${piece}`) && name.slice(0, -piece.length - 1);
    points += ARMOR[material]?.[i] ?? 0;
  });
  return points;
}

/** Vanilla's damage after armor, without toughness. */
function afterArmor (damage, armor) {
  const stopped = Math.min(20, Math.max(armor / 5, armor - damage / 2));
  return damage * (1 - stopped / 25);
}

module.exports.server = function (serv) {
  const { registry } = serv;

  function target (mob) {
    let best = null;
    for (const player of serv.players) {
      if (player.world !== mob.world || player.gameMode !== 0 || player.health <= 0) continue;
      const distance = player.position.distanceTo(mob.position);
      if (distance <= SIGHT && (!best || distance < best.distance)) best = { player, distance };
    }
    return best;
  }

  /** Index of the difficulty (easy 0, normal 1, hard 2) into the per-difficulty tables. */
  const level = () => Math.min(serv.difficulty, 3) - 1;

  function hit (player, damage) {
    const dealt = afterArmor(damage[level()], armorPoints(player, registry));
    // Health stops at 0, as vanilla's: clients respawn on exactly 0.
    player.takeDamage({ damage: Math.min(dealt, player.health), animation: true });
  }

  serv.knockBack = (mob, player) => step(mob, player, -KNOCKBACK);

  /** One step of `speed` blocks towards (or, negative, away from) the player, facing it. */
  function step (mob, player, speed) {
    const towards = player.position.minus(mob.position);
    const flat = new Vec3(towards.x, 0, towards.z);
    const length = Math.hypot(flat.x, flat.z);
    if (length < 1e-6) return;
    mob.yaw = Math.round(((Math.atan2(-flat.x, flat.z) * 180) / Math.PI) * (256 / 360)) & 255;
    mob.sendPosition(mob.position.plus(flat.scaled(speed / length)), true);
  }

  serv.on("tick", (delta, tick) => {
    if (serv.difficulty === 0) return;
    for (const mob of Object.values(serv.entities)) {
      if (mob.type !== "mob" || mob.dead) continue;
      const melee = MELEE[mob.name];
      const ranged = RANGED[mob.name];
      if (!melee && !ranged) continue;
      if (melee?.neutral && !mob.provoked) continue;
      const seen = target(mob);
      if (!seen) continue;
      const { player, distance } = seen;
      if (melee) {
        if (distance > REACH - 0.5) step(mob, player, melee.speed);
        if (distance <= REACH && tick - (mob.lastHit ?? -MELEE_TICKS) >= MELEE_TICKS) {
          mob.lastHit = tick;
          hit(player, melee.damage);
        }
      } else {
        if (distance > ranged.keep) step(mob, player, ranged.speed);
        if (distance <= RANGE && tick - (mob.lastHit ?? 0) >= SHOT_TICKS) {
          mob.lastHit = tick;
          if (Math.random() < SHOT_HITS[level()]) hit(player, ranged.damage);
        }
      }
    }
  });
};

module.exports.player = function (player, serv) {
  // A hit mob is knocked back, and a neutral one fights back.
  player._client.on("attack", ({ entityId }) => {
    const mob = serv.entities[entityId];
    if (!mob || mob.type !== "mob" || mob.dead) return;
    mob.provoked = true;
    if (serv.difficulty > 0 && (MELEE[mob.name] || RANGED[mob.name])) serv.knockBack(mob, player);
  });
};
