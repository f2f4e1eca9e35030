//! The Mineflayer-style bot API on a live connection: state, equipment, placing, entities.

use std::sync::Arc;
use std::time::Duration;

use agent::session::bundled_server::BundledServer;
use engine::{Engine, SkillLibrary};
use serde_json::json;

use crate::support::{connect, run_skill, runtime, skill_folder};

const GEAR_UP: &str = r#"
async function gearUp(bot) {
  bot.chat(`/give ${bot.username} iron_helmet 1`);
  bot.chat(`/give ${bot.username} dirt 5`);
  for (let tick = 0; tick < 60 && (bot.inventory.count("dirt") < 5 || bot.inventory.count("iron_helmet") < 1); tick++) {
    await bot.waitForTicks(1);
  }
  await bot.equip(bot.inventory.findInventoryItem("iron_helmet"), "head");
  await bot.equip("dirt", "hand");
  const feet = bot.entity.position.floored();
  const ground = bot.blockAt(feet.offset(2, -1, 0));
  await bot.placeBlock(ground, new Vec3(0, 1, 0));
  let wrong;
  try { await bot.equip("dirt", "feet"); } catch (err) { wrong = err.message; }
  return {
    groundProperties: bot.blockAt(feet.offset(0, -1, 0)).getProperties(),
    biome: bot.blockAt(feet).biome?.name,
    bareGrass: bot.findBlocks({ matching: (b) => b.name === "grass_block" && !b.getProperties().snowy, maxDistance: 8, count: 5 }).length,
    head: bot.inventory.slots[5]?.name,
    held: bot.heldItem?.name,
    placed: bot.blockAt(feet.offset(2, 0, 0)).name,
    dirt: bot.inventory.count("dirt"),
    wrong,
    health: bot.health,
    food: bot.food,
    mode: bot.game.gameMode,
  };
}"#;

const FIND_GOLEM: &str = r#"
async function findGolem(bot) {
  bot.chat("/summon iron_golem");
  let golem = null;
  for (let tick = 0; tick < 100 && !golem; tick++) {
    await bot.waitForTicks(1);
    golem = bot.nearestEntity((entity) => entity.name === "iron_golem");
  }
  if (!golem) return null;
  await bot.lookAt(golem.position.offset(0, 1, 0));
  return { name: golem.name, type: golem.type, listed: golem.id in bot.entities };
}"#;

const WALK: &str = r#"
async function walkGoals(bot) {
  const start = bot.entity.position.floored();
  const target = start.offset(6, 0, 3);
  await bot.pathfinder.goto(new GoalNear(target.x, target.y, target.z, 1));
  const near = bot.entity.position.distanceTo(target.offset(0.5, 0, 0.5)) <= 2;
  const spot = start.offset(-4, 0, 0);
  await bot.pathfinder.goto(new GoalPlaceBlock(spot, bot.world, {}));
  const here = bot.entity.position.floored();
  const outsideSpot = !here.equals(spot);
  await bot.pathfinder.goto(new GoalLookAtBlock(start.offset(0, -1, -5), bot.world));
  bot.pathfinder.setGoal(new GoalXZ(start.x + 12, start.z));
  let moving = false;
  for (let tick = 0; tick < 20 && !moving; tick++) { await bot.waitForTicks(1); moving = bot.pathfinder.isMoving(); }
  bot.pathfinder.stop();
  await bot.waitForTicks(5);
  return { near, outsideSpot, moving, stopped: !bot.pathfinder.isMoving() };
}"#;

#[test]
fn pathfinder_goals_and_background_goals_work_on_the_test_server() {
    let result = run_skill("walker", "walkGoals", WALK, Duration::from_secs(60));
    assert_eq!(
        result,
        json!({ "near": true, "outsideSpot": true, "moving": true, "stopped": true })
    );
}

#[test]
fn state_equipment_placing_and_entities_work_on_the_test_server() {
    let result = run_skill("builder", "gearUp", GEAR_UP, Duration::from_secs(30));
    assert_eq!(result["head"], "iron_helmet");
    assert_eq!(result["held"], "dirt");
    assert_eq!(
        result["placed"], "dirt",
        "the server placed the block: {result}"
    );
    assert_eq!(result["dirt"], 4);
    assert!(
        result["wrong"]
            .as_str()
            .unwrap()
            .contains("dirt cannot be worn there"),
        "{result}"
    );
    assert_eq!(result["health"], 20);
    assert_eq!(result["mode"], "survival");
    assert_eq!(
        result["groundProperties"],
        json!({ "snowy": false }),
        "grass_block's state, typed"
    );
    assert_eq!(
        result["bareGrass"], 5,
        "a predicate over block states finds the ground"
    );
    assert_eq!(result["biome"], "plains", "superflat is plains");

    let result = run_skill("spotter", "findGolem", FIND_GOLEM, Duration::from_secs(30));
    assert_eq!(
        result,
        json!({ "name": "iron_golem", "type": "mob", "listed": true })
    );
}

const LISTEN: &str = r#"
async function listen(bot) {
  const spawned = new Promise((resolve) => bot.on("entitySpawn", (entity) => {
    if (entity.name === "iron_golem") resolve(entity.name);
  }));
  const said = new Promise((resolve) => bot.once("chat", (username, message) => resolve({ username, message })));
  bot.chat("/summon iron_golem");
  return { golem: await spawned, said: await said, timeKnown: bot.time.age > 0, dayTime: bot.time.isDay };
}"#;

#[test]
fn skills_hear_chat_and_entity_events_from_the_server() {
    let skills = skill_folder(&[("listen", LISTEN)]);
    let server = BundledServer::start().unwrap();
    let runtime = runtime();
    let bot = Arc::new(connect(&runtime, &server.address(), "listener"));
    let operator = connect(&runtime, &server.address(), "speaker");
    let engine = Arc::new(
        Engine::start(bot.clone(), SkillLibrary::load_dir(skills.path()).unwrap()).unwrap(),
    );
    let running = {
        let engine = engine.clone();
        runtime.spawn(async move { engine.run("listen", vec![], Duration::from_secs(20)).await })
    };
    std::thread::sleep(Duration::from_secs(2));
    operator.chat("hello there").unwrap();
    let outcome = runtime.block_on(running).unwrap().unwrap();
    assert!(
        outcome.success,
        "{:?}\nserver log:\n{}",
        outcome.error,
        server.log()
    );
    assert_eq!(
        outcome.result,
        json!({ "golem": "iron_golem", "said": { "username": "speaker", "message": "hello there" }, "timeKnown": true, "dayTime": true })
    );
}

const EAT: &str = r#"
async function eat(bot) {
  bot.chat(`/give ${bot.username} bread 2`);
  bot.chat("/food 10");
  for (let tick = 0; tick < 60 && (bot.inventory.count("bread") < 2 || bot.food > 10); tick++) await bot.waitForTicks(1);
  const saturated = bot.foodSaturation > 0;
  await bot.equip("bread", "hand");
  await bot.consume();
  return { food: bot.food, bread: bot.inventory.count("bread"), saturated };
}"#;

#[test]
fn a_hungry_bot_eats_what_it_holds() {
    let result = run_skill("eater", "eat", EAT, Duration::from_secs(30));
    // Bread restores 5 food points.
    assert_eq!(result, json!({ "food": 15, "bread": 1, "saturated": true }));
}

const UNREACHABLE: &str = r#"
async function unreachable(bot) {
  const feet = bot.entity.position.floored();
  const started = Date.now();
  try {
    await bot.pathfinder.goto(new GoalBlock(feet.x, feet.y + 30, feet.z));
    return { error: null };
  } catch (err) {
    return { error: err.message, seconds: Math.round((Date.now() - started) / 1000) };
  }
}"#;

#[test]
fn an_unreachable_goal_is_an_error_not_a_hang() {
    let result = run_skill(
        "climber",
        "unreachable",
        UNREACHABLE,
        Duration::from_secs(60),
    );
    let error = result["error"]
        .as_str()
        .unwrap_or_else(|| panic!("the bot claims to have arrived: {result}"));
    assert!(error.starts_with("no path to block"), "{error}");
    assert!(
        result["seconds"].as_u64().unwrap() < 30,
        "it gave up in time: {result}"
    );
}

const DIG_DOWN: &str = r#"
async function digDown(bot) {
  const feet = bot.entity.position.floored();
  const below = new GoalBlock(feet.x + 2, feet.y - 2, feet.z);
  const careful = new Movements(bot, mcData);
  careful.canDig = false;
  bot.pathfinder.setMovements(careful);
  let refused = null;
  try { await bot.pathfinder.goto(below); } catch (err) { refused = err.message; }
  bot.pathfinder.setMovements(new Movements(bot, mcData));
  await bot.pathfinder.goto(below);
  return { refused: refused !== null, arrivedAt: bot.entity.position.floored().y - feet.y };
}"#;

#[test]
fn movements_decide_whether_the_pathfinder_may_dig() {
    let result = run_skill("digger", "digDown", DIG_DOWN, Duration::from_secs(60));
    assert_eq!(result, json!({ "refused": true, "arrivedAt": -2 }));
}

const DIG_STONE: &str = r#"
async function digStone(bot) {
  const here = bot.entity.position.floored();
  const digAndWalkOnto = async (position) => {
    await bot.dig(bot.blockAt(position));
    await bot.pathfinder.goto(new GoalBlock(position.x, position.y, position.z));
    await bot.waitForTicks(20);
    return bot.inventory.count("cobblestone");
  };
  const [left, right] = [here.offset(-2, 0, 0), here.offset(2, 0, 0)];
  bot.chat(`/setblock ${left.x} ${left.y} ${left.z} stone`);
  bot.chat(`/setblock ${right.x} ${right.y} ${right.z} stone`);
  await bot.waitForTicks(10);
  const byHand = await digAndWalkOnto(left);
  bot.chat("/give @s wooden_pickaxe 1");
  await bot.waitForTicks(10);
  await bot.equip("wooden_pickaxe", "hand");
  await bot.pathfinder.goto(new GoalNear(right.x, right.y, right.z, 2));
  return [byHand, await digAndWalkOnto(right)];
}
"#;

#[test]
fn stone_drops_cobblestone_only_to_a_pickaxe() {
    assert_eq!(
        run_skill("quarry", "digStone", DIG_STONE, Duration::from_secs(60)),
        json!([0, 1])
    );
}

// In odyssey's format: the plain bot.sleep, without the waits Voyager's harness adds around it.
const SLEEP_THE_NIGHT: &str = r#"skill({ description: "sleeps through the night in a bed it places" });
async function sleepTheNight(bot) {
  const feet = bot.entity.position.floored();
  bot.chat(`/setblock ${feet.x + 1} ${feet.y} ${feet.z} red_bed`);
  bot.chat("/time set 18000");
  for (let tick = 0; tick < 200 && bot.time.timeOfDay < 12542; tick++) await bot.waitForTicks(1);
  const bed = bot.blockAt(feet.offset(1, 0, 0));
  await bot.sleep(bed);
  const asleep = bot.isSleeping;
  // Alone on the server, the bot sleeps the night away within 100 ticks.
  for (let tick = 0; tick < 200 && bot.isSleeping; tick++) await bot.waitForTicks(1);
  // The new day's time may come a moment after the bot is up.
  for (let tick = 0; tick < 40 && bot.time.timeOfDay >= 1000; tick++) await bot.waitForTicks(1);
  return [bed.name, asleep, bot.isSleeping, bot.time.timeOfDay < 1000];
}
"#;

#[test]
fn the_bot_sleeps_through_the_night_in_a_bed() {
    assert_eq!(
        run_skill(
            "sleeper",
            "sleepTheNight",
            SLEEP_THE_NIGHT,
            Duration::from_secs(60)
        ),
        json!(["red_bed", true, false, true])
    );
}
