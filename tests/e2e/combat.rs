//! Combat on the test server: a summoned mob is killed and its drop picked up.

use std::time::Duration;

use serde_json::json;

use crate::support::{run_skill, skill_folder};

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
    let result = run_skill(
        "fighter",
        "killZombie",
        KILL_ZOMBIE,
        Duration::from_secs(60),
    );
    // 20 health, 6 damage a hit with an iron sword: the fourth hit kills.
    assert_eq!(
        result,
        json!({ "dead": true, "gone": true, "hits": 4, "flesh": 1 })
    );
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

const BOW_FIGHT: &str = r#"
async function bowFight(bot) {
  bot.chat("/give @s bow 1");
  bot.chat("/give @s arrow 16");
  const feet = bot.entity.position.floored();
  bot.chat(`/summon skeleton ${feet.x + 12} ${feet.y} ${feet.z + 5}`);
  let skeleton = null;
  for (let tick = 0; tick < 100 && !skeleton; tick++) {
    await bot.waitForTicks(1);
    skeleton = bot.nearestEntity((entity) => entity.name === "skeleton");
  }
  if (!skeleton) throw new Error("the skeleton never appeared");
  let stopped = 0;
  bot.on("auto_shot_stopped", () => { stopped += 1; });
  const hit = await shoot(bot, "bow", skeleton);
  // The body goes a second after death; the shooting loop notices the stop on its next turn.
  for (let tick = 0; tick < 60 && (bot.entities[skeleton.id] || stopped === 0); tick++) await bot.waitForTicks(1);
  return [hit, stopped, 16 - bot.inventory.count("arrow") > 0, Boolean(bot.entities[skeleton.id])];
}
"#;

#[test]
fn a_bow_kills_a_skeleton_from_a_distance() {
    let dir = skill_folder(&[("bowFight", BOW_FIGHT)]);
    let dirs = [
        std::path::PathBuf::from(graph::builtin::DIR),
        dir.path().to_path_buf(),
    ];
    let server = agent::session::bundled_server::BundledServer::start().unwrap();
    let runtime = crate::support::runtime();
    let bot = std::sync::Arc::new(crate::support::connect(
        &runtime,
        &server.address(),
        "archer",
    ));
    let engine = engine::Engine::start(bot, engine::SkillLibrary::load(&dirs).unwrap()).unwrap();
    let outcome = runtime
        .block_on(engine.run("bowFight", vec![], Duration::from_secs(90)))
        .unwrap();
    assert!(outcome.success, "{:?}\n{:?}", outcome.error, outcome.chat);
    // Killed by arrows (shoot says so), the shooting stopped once, arrows were used.
    assert_eq!(
        outcome.result,
        json!([true, 1, true, false]),
        "{:?}",
        outcome.chat
    );
}

const ARENA_ROUND: &str = r#"
async function arenaRound(bot) {
  bot.chat(`/give ${bot.username} iron_sword 1`);
  for (let tick = 0; tick < 60 && bot.inventory.count("iron_sword") < 1; tick++) await bot.waitForTicks(1);
  const refused = await combatEnv(bot, 40, 20, 100).then(() => "built", (err) => err.message);
  const arena = await combatEnv(bot, 5, 8, 20);
  const c = new Vec3(arena.centre.x, 20, arena.centre.z);
  const name = (dx, dy, dz) => bot.blockAt(c.offset(dx, dy, dz))?.name;
  const blocks = { floor: name(0, 0, 0), wall: name(8, 2, -3), roof: name(2, 5, 2), inside: name(3, 2, -4), outside: name(9, 2, 0) };
  // combatEnv leaves the server on easy; this round tests the set-up, not the fight.
  bot.chat("/difficulty peaceful");
  const summoned = await summonMob(bot, 2, 3, "zombie");
  const inArena = Object.values(bot.entities).filter((e) => e.name === "zombie" &&
    Math.abs(e.position.x - c.x) <= 7 && Math.abs(e.position.z - c.z) <= 7).length;
  const killed = [await killMob(bot, "zombie", 60), await killMob(bot, "zombie", 60)];
  const before = bot.entity.position;
  const cleared = await respawnAndClear(bot);
  return { refused, blocks, summoned, inArena, killed, cleared, carried: bot.inventory.items().length,
    moved: Math.round(bot.entity.position.xzDistanceTo(before)), mode: bot.game.gameMode };
}"#;

/// The long-term planning benchmark's set-up: an arena, mobs summoned into it, a clean reset.
#[test]
fn an_arena_round_builds_the_arena_summons_into_it_and_resets_the_bot() {
    let skills = skill_folder(&[("arenaRound", ARENA_ROUND)]);
    let dirs = [
        std::path::PathBuf::from(graph::builtin::DIR),
        skills.path().to_path_buf(),
    ];
    let server = agent::session::bundled_server::BundledServer::start().unwrap();
    let runtime = crate::support::runtime();
    let bot = std::sync::Arc::new(crate::support::connect(
        &runtime,
        &server.address(),
        "gladiator",
    ));
    let engine = engine::Engine::start(bot, engine::SkillLibrary::load(&dirs).unwrap()).unwrap();
    let outcome = runtime
        .block_on(engine.run("arenaRound", vec![], Duration::from_secs(180)))
        .unwrap();
    assert!(
        outcome.success,
        "{:?}\nserver log:\n{}",
        outcome.error,
        server.log()
    );
    let blocks = json!({ "floor": "sea_lantern", "wall": "sea_lantern", "roof": "sea_lantern", "inside": "air", "outside": "air" });
    assert_eq!(
        outcome.result["refused"],
        "combatEnv: the arena would be 68921 blocks, more than 32768"
    );
    assert_eq!(outcome.result["blocks"], blocks);
    assert_eq!(outcome.result["summoned"], 2);
    assert_eq!(outcome.result["inArena"], 2);
    assert_eq!(outcome.result["killed"], json!([true, true]));
    assert_eq!(outcome.result["cleared"], true);
    assert_eq!(outcome.result["carried"], 0);
    assert!(
        outcome.result["moved"].as_u64().unwrap() >= 140,
        "{}",
        outcome.result
    );
    assert_eq!(outcome.result["mode"], "survival");
}

const FOUGHT_BACK: &str = r#"
async function foughtBack(bot) {
  const hits = [];
  let last = bot.health;
  let died = false;
  bot.on("health", () => { if (bot.health < last) hits.push(+(last - bot.health).toFixed(3)); last = bot.health; });
  bot.on("death", () => { died = true; });
  const hitsTaken = async (n) => { for (let t = 0; t < 200 && hits.length < n; t++) await bot.waitForTicks(1); };
  const armor = { iron_helmet: "head", iron_chestplate: "torso", iron_leggings: "legs", iron_boots: "feet" };
  bot.chat("/difficulty easy");
  const feet = bot.entity.position.floored();
  bot.chat(`/summon zombie ${feet.x + 6} ${feet.y} ${feet.z}`);
  await hitsTaken(2);
  const bare = hits.slice(0, 2);
  bot.chat("/difficulty peaceful");
  for (const piece of Object.keys(armor)) bot.chat(`/give @s ${piece} 1`);
  for (let t = 0; t < 60 && bot.inventory.items().length < 4; t++) await bot.waitForTicks(1);
  for (const [piece, slot] of Object.entries(armor)) await bot.equip(piece, slot);
  bot.chat("/difficulty easy");
  await hitsTaken(4);
  const armoured = hits.slice(2, 4);
  for (const slot of Object.values(armor)) await bot.unequip(slot);
  for (let t = 0; t < 400 && !died; t++) await bot.waitForTicks(1);
  bot.chat("/difficulty peaceful");
  const below = () => bot.blockAt(bot.entity.position.offset(0, -1, 0))?.name;
  for (let t = 0; t < 100 && (bot.health < 20 || below() !== "grass_block"); t++) await bot.waitForTicks(1);
  const ground = below();
  return { bare, armoured, died, health: bot.health, ground };
}"#;

/// On easy a zombie walks up and hits for vanilla's 2.5, iron armor takes that to 1.125, and
/// a bot it kills respawns where it died, with its world around it.
#[test]
fn a_zombie_fights_back_armor_softens_its_hits_and_a_killed_bot_respawns() {
    let result = run_skill(
        "gladiator",
        "foughtBack",
        FOUGHT_BACK,
        Duration::from_secs(120),
    );
    assert_eq!(result["bare"], json!([2.5, 2.5]), "{result}");
    assert_eq!(result["armoured"], json!([1.125, 1.125]), "{result}");
    assert_eq!(result["died"], true, "{result}");
    assert_eq!(result["health"], 20, "{result}");
    assert_eq!(
        result["ground"], "grass_block",
        "the chunks came back after the respawn: {result}"
    );
}
