//! Combat on the test server: a summoned mob is killed and its drop picked up.

use std::time::Duration;

use serde_json::json;

use crate::support::run_skill;

const KILL_ZOMBIE: &str = r#"
async function killZombie(bot) {
  bot.chat(`/give ${bot.username} iron_sword 1`);
  for (let tick = 0; tick < 60 && bot.inventory.count("iron_sword") < 1; tick++) await bot.waitForTicks(1);
  await bot.equip("iron_sword", "hand");
  const feet = bot.entity.position.floored();
  bot.chat(`/summon zombie ${feet.x + 2} ${feet.y} ${feet.z}`);
  let zombie = null;
  for (let tick = 0; tick < 100 && !zombie; tick++) {
    await bot.waitForTicks(1);
    zombie = bot.nearestEntity((entity) => entity.name === "zombie");
  }
  if (!zombie) throw new Error("the zombie never appeared");
  let dead = false;
  let gone = false;
  bot.on("entityDead", (entity) => { if (entity.id === zombie.id) dead = true; });
  bot.on("entityGone", (entity) => { if (entity.id === zombie.id) gone = true; });
  let hits = 0;
  while (!dead && hits < 10) {
    await bot.attack(zombie);
    hits += 1;
    await bot.waitForTicks(12);
  }
  for (let tick = 0; tick < 60 && !gone; tick++) await bot.waitForTicks(1);
  let drop = null;
  for (let tick = 0; tick < 60 && !drop; tick++) {
    drop = bot.nearestEntity((entity) => entity.name === "item");
    if (!drop) await bot.waitForTicks(1);
  }
  if (drop) {
    const at = drop.position.floored();
    await bot.pathfinder.goto(new GoalBlock(at.x, feet.y, at.z)).catch(() => {});
  }
  for (let tick = 0; tick < 60 && bot.inventory.count("rotten_flesh") < 1; tick++) await bot.waitForTicks(1);
  return { dead, gone, hits, flesh: bot.inventory.count("rotten_flesh") };
}"#;

#[test]
fn a_summoned_zombie_is_killed_and_its_drop_picked_up() {
    let result = run_skill("fighter", "killZombie", KILL_ZOMBIE, Duration::from_secs(60));
    // 20 health, 6 damage a hit with an iron sword: the fourth hit kills.
    assert_eq!(result, json!({ "dead": true, "gone": true, "hits": 4, "flesh": 1 }));
}

const PVP_ZOMBIE: &str = r#"
async function pvpZombie(bot) {
  bot.chat(`/give ${bot.username} stone_sword 1`);
  for (let tick = 0; tick < 60 && bot.inventory.count("stone_sword") < 1; tick++) await bot.waitForTicks(1);
  await bot.equip("stone_sword", "hand");
  const feet = bot.entity.position.floored();
  bot.chat(`/summon zombie ${feet.x + 4} ${feet.y} ${feet.z + 1}`);
  let zombie = null;
  for (let tick = 0; tick < 100 && !zombie; tick++) {
    await bot.waitForTicks(1);
    zombie = bot.nearestEntity((entity) => entity.name === "zombie");
  }
  if (!zombie) throw new Error("the zombie never appeared");
  let stopped = false;
  bot.once("stoppedAttacking", () => { stopped = true; });
  const gone = new Promise((resolve) => bot.on("entityGone", (entity) => { if (entity.id === zombie.id) resolve(true); }));
  bot.pvp.attack(zombie);
  return { gone: await gone, stopped };
}"#;

#[test]
fn pvp_walks_up_to_a_zombie_and_fights_it_to_death() {
    // A stone sword does 5 damage: four hits, each when the cooldown allows, after a walk.
    let result = run_skill("brawler", "pvpZombie", PVP_ZOMBIE, Duration::from_secs(60));
    assert_eq!(result, json!({ "gone": true, "stopped": true }));
}
