//! The engine on an in-memory bot: loading, results, errors, limits and the sandbox.

use std::sync::Arc;
use std::time::Duration;

use engine::fake_backend::FakeBot;
use engine::{BotBackend, Engine, SkillErrorKind, SkillLibrary};
use protocol::BlockPos;
use serde_json::json;

mod support;

use support::{LIMIT, block_on, mob, start, write_skills};

const SAY: &str = "async function say(bot, text) { bot.chat(text); return text.length; }";

#[test]
fn runs_a_skill_and_returns_its_result_and_chat() {
    let (bot, engine, _dir) = start(&[("say", SAY)]);
    let outcome = block_on(engine.run("say", vec![json!("hello")], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!(5));
    assert_eq!(outcome.chat, vec!["hello"]);
    assert_eq!(bot.said(), vec!["hello"]);
}

#[test]
fn skills_call_each_other_and_use_the_bot_api() {
    let mine = r#"
async function mineOne(bot, name) {
  const block = bot.findBlock({ matching: name, maxDistance: 16 });
  if (!block) { bot.chat(`No ${name} nearby`); return 0; }
  await bot.pathfinder.goto(new GoalBlock(block.position.x, block.position.y + 1, block.position.z));
  await bot.dig(bot.blockAt(block.position));
  return bot.inventory.count(name);
}"#;
    let twice = "async function mineTwo(bot) { await mineOne(bot, 'stone'); return await mineOne(bot, 'stone'); }";
    let (bot, engine, _dir) = start(&[("mineOne", mine), ("mineTwo", twice)]);
    bot.set_block(BlockPos::new(2, 4, 0), "stone");
    bot.set_block(BlockPos::new(-3, 4, 1), "stone");
    let outcome = block_on(engine.run("mineTwo", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!(2));
    let third = block_on(engine.run("mineOne", vec![json!("stone")], LIMIT)).unwrap();
    assert_eq!(third.chat, vec!["No stone nearby"]);
}

#[test]
fn vec3_behaves_like_the_vec3_package() {
    let skill = r#"
async function vectors(bot) {
  const a = new Vec3(1, 2, 3);
  const b = a.offset(1, 0, 0).plus(new Vec3(0, 1, 0));
  return [b.toArray(), a.distanceTo(new Vec3(1, 2, 6)), a.equals(a.clone()), a.floored().x];
}"#;
    let (_bot, engine, _dir) = start(&[("vectors", skill)]);
    let outcome = block_on(engine.run("vectors", vec![], LIMIT)).unwrap();
    assert_eq!(outcome.result, json!([[2, 3, 3], 3, true, 1]));
}

#[test]
fn an_unknown_skill_names_the_closest_ones() {
    let (_bot, engine, _dir) = start(&[
        ("say", SAY),
        ("mineBlock", "async function mineBlock(bot) {}"),
    ]);
    let outcome = block_on(engine.run("mineBlok", vec![], LIMIT)).unwrap();
    let error = outcome.error.unwrap();
    assert_eq!(error.kind, SkillErrorKind::UnknownSkill);
    assert!(
        error.message.contains("did you mean mineBlock"),
        "{}",
        error.message
    );
}

#[test]
fn a_throwing_skill_reports_its_file_and_line() {
    let skill =
        "async function broken(bot) {\n  const x = 1;\n  throw new Error('no pickaxe');\n}\n";
    let (_bot, engine, dir) = start(&[("broken", skill)]);
    let error = block_on(engine.run("broken", vec![], LIMIT))
        .unwrap()
        .error
        .unwrap();
    assert_eq!(error.kind, SkillErrorKind::Threw);
    assert!(error.message.contains("no pickaxe"), "{}", error.message);
    assert_eq!(
        error.file.as_deref(),
        Some(dir.path().join("broken.js").to_str().unwrap())
    );
    assert_eq!(error.line, Some(3));
}

#[test]
fn an_error_from_the_bot_reaches_the_skill_as_an_exception() {
    let skill =
        "async function digAir(bot) {\n  await bot.dig(bot.blockAt(new Vec3(0, 9, 0)));\n}\n";
    let (_bot, engine, _dir) = start(&[("digAir", skill)]);
    let error = block_on(engine.run("digAir", vec![], LIMIT))
        .unwrap()
        .error
        .unwrap();
    assert!(
        error.message.contains("there is no block there"),
        "{}",
        error.message
    );
    assert_eq!(error.line, Some(2));
}

#[test]
fn a_skill_awaiting_forever_is_stopped_and_the_next_one_runs() {
    let hang = "async function hang(bot) { bot.chat('waiting'); await bot.waitForTicks(1000000); }";
    let (bot, engine, _dir) = start(&[("hang", hang), ("say", SAY)]);
    let outcome = block_on(engine.run("hang", vec![], Duration::from_millis(300))).unwrap();
    assert_eq!(outcome.error.unwrap().kind, SkillErrorKind::Timeout);
    assert_eq!(outcome.chat, vec!["waiting"]);
    assert_eq!(bot.stops(), 1, "the bot is told to stop what it was doing");
    let next = block_on(engine.run("say", vec![json!("after")], LIMIT)).unwrap();
    assert!(next.success, "{:?}", next.error);
}

#[test]
fn a_busy_loop_is_stopped_and_the_next_skill_runs() {
    let spin = "async function spin(bot) { bot.chat('spinning'); while (true) {} }";
    let spin_later = "async function spinLater(bot) { await bot.waitForTicks(1); for (;;) {} }";
    let (_bot, engine, _dir) = start(&[("spin", spin), ("spinLater", spin_later), ("say", SAY)]);
    for skill in ["spin", "spinLater"] {
        let outcome = block_on(engine.run(skill, vec![], Duration::from_millis(300))).unwrap();
        assert_eq!(
            outcome.error.unwrap().kind,
            SkillErrorKind::Timeout,
            "{skill}"
        );
        let next = block_on(engine.run("say", vec![json!("still here")], LIMIT)).unwrap();
        assert!(next.success, "after {skill}: {:?}", next.error);
        assert_eq!(next.chat, vec!["still here"]);
    }
}

/// The events `engine` emits from now on, as JSON.
fn record_events(engine: &Engine) -> Arc<std::sync::Mutex<Vec<serde_json::Value>>> {
    let seen = Arc::new(std::sync::Mutex::new(Vec::new()));
    let sink = seen.clone();
    engine.on_event(move |event| {
        sink.lock()
            .unwrap()
            .push(serde_json::to_value(event).unwrap())
    });
    seen
}

/// Calls `engine.stop()` from another thread once the skill has said something, so the stop
/// lands while it runs.
fn stop_once_running(engine: &Arc<Engine>, bot: &Arc<FakeBot>) -> std::thread::JoinHandle<bool> {
    let (engine, bot) = (engine.clone(), bot.clone());
    std::thread::spawn(move || {
        while bot.said().is_empty() {
            std::thread::sleep(Duration::from_millis(5));
        }
        engine.stop()
    })
}

#[test]
fn a_stopped_skill_fails_as_stopped_whether_awaiting_or_spinning_and_the_next_runs() {
    let hang = "async function hang(bot) { bot.chat('waiting'); await bot.waitForTicks(1000000); }";
    let spin = "async function spin(bot) { bot.chat('spinning'); while (true) {} }";
    for (name, source) in [("hang", hang), ("spin", spin)] {
        let (bot, engine, _dir) = start(&[(name, source), ("say", SAY)]);
        let engine = Arc::new(engine);
        assert!(!engine.stop(), "nothing runs yet");
        let stopper = stop_once_running(&engine, &bot);
        let outcome = block_on(engine.run(name, vec![], LIMIT)).unwrap();
        assert!(stopper.join().unwrap(), "{name}: stop found the run");
        let error = outcome.error.unwrap();
        assert_eq!(
            error.kind,
            SkillErrorKind::Stopped,
            "{name}: {}",
            error.message
        );
        assert!(outcome.elapsed < LIMIT, "{name} stopped before its limit");
        assert_eq!(
            bot.stops(),
            1,
            "{name}: the bot is told to stop what it was doing"
        );
        let next = block_on(engine.run("say", vec![json!("after")], LIMIT)).unwrap();
        assert!(next.success, "after {name}: {:?}", next.error);
    }
}

#[test]
fn listeners_hear_each_run_start_and_end_in_order() {
    let broken = "async function broken(bot) { throw new Error('no pickaxe'); }";
    let (_bot, engine, _dir) = start(&[("say", SAY), ("broken", broken)]);
    let events = record_events(&engine);
    block_on(engine.run("say", vec![json!("hi")], LIMIT)).unwrap();
    block_on(engine.run("broken", vec![], LIMIT)).unwrap();
    let seen = events.lock().unwrap().clone();
    let kinds: Vec<(&str, &str)> = seen
        .iter()
        .map(|e| (e["type"].as_str().unwrap(), e["skill"].as_str().unwrap()))
        .collect();
    assert_eq!(
        kinds,
        [
            ("skill_started", "say"),
            ("skill_finished", "say"),
            ("skill_started", "broken"),
            ("skill_failed", "broken")
        ]
    );
    assert_eq!(seen[0]["args"], json!(["hi"]));
    assert_eq!(seen[1]["result"], json!(2));
    assert_eq!(seen[1]["chat"], json!(["hi"]));
    assert_eq!(seen[3]["error"]["kind"], "threw");
    assert!(
        seen[3]["error"]["message"]
            .as_str()
            .unwrap()
            .contains("no pickaxe")
    );
}

#[test]
fn a_promise_nothing_can_settle_is_reported_at_once() {
    let stuck = "async function stuck(bot) { await new Promise(() => {}); }";
    let (_bot, engine, _dir) = start(&[("stuck", stuck), ("say", SAY)]);
    let outcome = block_on(engine.run("stuck", vec![], LIMIT)).unwrap();
    assert_eq!(outcome.error.unwrap().kind, SkillErrorKind::NeverSettles);
    assert!(outcome.elapsed < LIMIT);
    assert!(
        block_on(engine.run("say", vec![json!("x")], LIMIT))
            .unwrap()
            .success
    );
}

#[test]
fn skills_reach_no_file_system_network_or_process() {
    let probe = r#"
async function probe(bot) {
  return ["Deno", "require", "process", "fetch", "XMLHttpRequest", "WebSocket", "__odysseyInvoke"]
    .filter((name) => typeof globalThis[name] !== "undefined");
}"#;
    let (_bot, engine, _dir) = start(&[("probe", probe)]);
    let outcome = block_on(engine.run("probe", vec![], LIMIT)).unwrap();
    assert_eq!(outcome.result, json!([]), "globals a skill must not see");
}

#[test]
fn a_syntax_error_names_the_file_and_line_and_the_rest_of_the_library_runs() {
    let dir = tempfile::tempdir().unwrap();
    write_skills(
        dir.path(),
        &[
            ("good", SAY),
            ("bad", "async function bad(bot) {\n  const = 3;\n}\n"),
        ],
    );
    let library = SkillLibrary::load_dir(dir.path()).unwrap();
    let errors: Vec<_> = library.errors().collect();
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert_eq!(
        errors[0].file,
        std::fs::canonicalize(dir.path()).unwrap().join("bad.js")
    );
    assert_eq!(errors[0].line, 2);
    let engine = Engine::start(Arc::new(FakeBot::new()), library).unwrap();
    assert!(
        block_on(engine.run("say", vec![json!("x")], LIMIT))
            .unwrap()
            .success
    );
    let missing = block_on(engine.run("bad", vec![], LIMIT))
        .unwrap()
        .error
        .unwrap();
    assert_eq!(missing.kind, SkillErrorKind::UnknownSkill);
    assert!(
        missing
            .message
            .contains("its file was left out for its errors")
            && missing.message.contains("bad.js:2: error:"),
        "{}",
        missing.message
    );
}

#[test]
fn a_voyager_file_defines_the_functions_it_holds() {
    let (_bot, engine, _dir) = start(&[(
        "useChest",
        "async function openIt(bot) { return 1; }\nasync function closeIt(bot) { return (await openIt(bot)) + 1; }",
    )]);
    let outcome = block_on(engine.run("closeIt", vec![], LIMIT)).unwrap();
    assert_eq!(outcome.result, json!(2), "{:?}", outcome.error);
}

#[test]
fn declared_metadata_is_readable_from_the_skill() {
    let skill = "skill({ description: \"four sticks\", yields: [{ item: \"stick\", count: 4 }] });\nasync function craftSticks(bot) { return [craftSticks.meta.description, craftSticks.meta.yields[0].count]; }";
    let (_bot, engine, _dir) = start(&[("craftSticks", skill)]);
    let outcome = block_on(engine.run("craftSticks", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.result,
        json!(["four sticks", 4]),
        "{:?}",
        outcome.error
    );
}

#[test]
fn pathfinder_goals_reach_rust_with_their_kind_and_coordinates() {
    let skill = r#"
async function walk(bot) {
  await bot.pathfinder.goto(new GoalNear(3.7, 4, -5.2, 2));
  const here = bot.entity.position;
  try {
    await bot.pathfinder.goto(new GoalNearXZ(1, 2, 3));
  } catch (err) {
    return [here.toArray(), String(err.message)];
  }
}"#;
    let (_bot, engine, _dir) = start(&[("walk", skill)]);
    let outcome = block_on(engine.run("walk", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.result[0],
        json!([3.5, 4.5, -5.5]),
        "GoalNear floors its block"
    );
    let message = outcome.result[1].as_str().unwrap();
    assert!(message.contains("within 3 of column (1, 2)"), "{message}");
}

#[test]
fn mc_data_has_26_1_ids_and_the_old_names() {
    let skill = r#"
async function data(bot) {
  return [mcData.itemsByName.oak_log.id, mcData.blocksByName.oak_log.id, mcData.items[934].name,
    mcData.itemsByName.leather_cap.name, "leather_cap" in mcData.itemsByName,
    Object.keys(mcData.itemsByName).includes("leather_cap"), bot.registry === mcData,
    mcData.version.minecraftVersion];
}"#;
    let (_bot, engine, _dir) = start(&[("data", skill)]);
    let outcome = block_on(engine.run("data", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.result,
        json!([
            134,
            49,
            "iron_pickaxe",
            "leather_helmet",
            true,
            false,
            true,
            "26.1"
        ])
    );
}

#[test]
fn an_unknown_item_name_is_an_error_naming_the_closest() {
    let skill = "async function typo(bot) {\n  return bot.inventory.count('oak_lgo');\n}\n";
    let (_bot, engine, _dir) = start(&[("typo", skill)]);
    let error = block_on(engine.run("typo", vec![], LIMIT))
        .unwrap()
        .error
        .unwrap();
    assert!(
        error.message.contains("no item is named oak_lgo")
            && error.message.contains("did you mean oak_log"),
        "{}",
        error.message
    );
    assert_eq!(error.line, Some(2));
}

#[test]
fn equipping_moves_items_and_held_item_follows() {
    let skill = r#"
async function gear(bot) {
  const before = bot.inventory.emptySlotCount();
  await bot.equip(bot.inventory.findInventoryItem("stone_pickaxe"), "hand");
  const held = bot.heldItem.name;
  await bot.equip(mcData.itemsByName.iron_helmet.id, "head");
  const head = bot.inventory.slots[5]?.name;
  let missing;
  try { await bot.equip("diamond_sword", "hand"); } catch (err) { missing = err.message; }
  return [before, held, bot.quickBarSlot, head, bot.inventory.slots.length, missing];
}"#;
    let (bot, engine, _dir) = start(&[("gear", skill)]);
    bot.give(20, "stone_pickaxe", 1);
    bot.give(38, "iron_helmet", 1);
    let outcome = block_on(engine.run("gear", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.result,
        json!([
            34,
            "stone_pickaxe",
            0,
            "iron_helmet",
            46,
            "cannot equip diamond_sword: none in the inventory"
        ])
    );
}

#[test]
fn entities_are_found_nearest_first_and_can_be_attacked() {
    let skill = r#"
async function hunt(bot) {
  const golem = bot.nearestEntity((e) => e.name === "iron_golem");
  const any = bot.nearestEntity();
  await bot.attack(golem);
  return [golem.id, golem.type, golem.displayName, any.id, Object.keys(bot.entities).length,
    bot.nearestEntity((e) => e.name === "zombie")];
}"#;
    let (bot, engine, _dir) = start(&[("hunt", skill)]);
    bot.add_entity(mob(7, "iron_golem", 9.0));
    bot.add_entity(mob(8, "iron_golem", 4.0));
    bot.add_entity(mob(9, "pig", 2.0));
    let outcome = block_on(engine.run("hunt", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([8, "mob", "Iron Golem", 9, 3, null]));
    assert_eq!(bot.attacked(), vec![8]);
}

#[test]
fn placing_a_block_takes_it_from_the_hand() {
    let skill = r#"
async function build(bot) {
  await bot.placeBlock(bot.blockAt(new Vec3(0, 4, 0)), new Vec3(0, 1, 0));
  let bad;
  try { await bot.placeBlock(bot.blockAt(new Vec3(0, 4, 0)), new Vec3(1, 1, 0)); } catch (err) { bad = err.message; }
  return [bot.blockAt(new Vec3(0, 5, 0)).name, bot.inventory.count("dirt"), bad];
}"#;
    let (bot, engine, _dir) = start(&[("build", skill)]);
    bot.set_block(BlockPos::new(0, 4, 0), "grass_block");
    bot.give(36, "dirt", 3);
    let outcome = block_on(engine.run("build", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result[0], "dirt");
    assert_eq!(outcome.result[1], 2);
    assert!(outcome.result[2].as_str().unwrap().contains("unit vector"));
}

#[test]
fn self_state_and_angles_use_mineflayer_units() {
    let skill = r#"
async function status(bot) {
  await bot.look(Math.PI / 2, 0.5);
  return [bot.health, bot.food, bot.oxygenLevel, bot.game.gameMode, bot.username, bot.version,
    Math.round(bot.entity.yaw * 1000) / 1000, Math.round(bot.entity.pitch * 1000) / 1000, bot.entity.onGround];
}"#;
    let (_bot, engine, _dir) = start(&[("status", skill)]);
    let outcome = block_on(engine.run("status", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.result,
        json!([20, 20, 20, "survival", "fake", "26.1", 1.571, 0.5, true])
    );
}

#[test]
fn the_best_tool_is_equipped_for_a_block() {
    let skill = r#"
async function pickTool(bot) {
  const stone = bot.blockAt(new Vec3(1, 4, 0));
  const chosen = (await bot.tool.equipForBlock(stone)).name;
  const dirtTool = await bot.tool.equipForBlock(bot.blockAt(new Vec3(2, 4, 0)));
  let refused;
  try { await bot.tool.equipForBlock(bot.blockAt(new Vec3(3, 4, 0)), { requireHarvest: true }); }
  catch (err) { refused = err.message; }
  await bot.equip("wooden_pickaxe", "hand");
  // 26.1 gives ores the material "incorrect_for_wooden_tool": the harvesting tools tell the kind.
  const forIron = (await bot.tool.equipForBlock(bot.blockAt(new Vec3(4, 4, 0)))).name;
  return [chosen, bot.heldItem.name, dirtTool, refused, forIron];
}"#;
    let (bot, engine, _dir) = start(&[("pickTool", skill)]);
    bot.set_block(BlockPos::new(1, 4, 0), "stone");
    bot.set_block(BlockPos::new(2, 4, 0), "dirt");
    bot.set_block(BlockPos::new(3, 4, 0), "obsidian");
    bot.set_block(BlockPos::new(4, 4, 0), "iron_ore");
    bot.give(20, "wooden_pickaxe", 1);
    bot.give(21, "golden_pickaxe", 1);
    bot.give(22, "stone_pickaxe", 1);
    let outcome = block_on(engine.run("pickTool", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result[0], "stone_pickaxe");
    assert_eq!(outcome.result[1], "stone_pickaxe");
    assert_eq!(
        outcome.result[2],
        json!(null),
        "no tool helps with dirt among pickaxes"
    );
    let refused = outcome.result[3].as_str().unwrap();
    assert!(
        refused.contains("can harvest obsidian") && refused.contains("diamond_pickaxe"),
        "{refused}"
    );
    assert_eq!(outcome.result[4], "stone_pickaxe");
}

#[test]
fn collect_block_digs_each_target_and_counts_them() {
    let skill = r#"
async function collect(bot) {
  const targets = bot.findBlocks({ matching: "oak_log", maxDistance: 16, count: 5 }).map((p) => bot.blockAt(p));
  const dug = await bot.collectBlock.collect(targets);
  return [targets.length, dug, bot.inventory.count("oak_log")];
}"#;
    let (bot, engine, _dir) = start(&[("collect", skill)]);
    bot.set_block(BlockPos::new(2, 4, 0), "oak_log");
    bot.set_block(BlockPos::new(2, 5, 0), "oak_log");
    let outcome = block_on(engine.run("collect", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([2, 2, 2]));
}

#[test]
fn set_goal_walks_in_the_background_and_stop_forgets_it() {
    let skill = r#"
async function wander(bot) {
  bot.pathfinder.setGoal(new GoalBlock(4, 5, 4));
  const set = bot.pathfinder.goal instanceof GoalBlock;
  await bot.waitForTicks(1);
  const arrived = bot.entity.position.floored().toArray();
  bot.pathfinder.setGoal(new GoalCompositeAny([new GoalY(3), new GoalInvert(new GoalXZ(0, 0))]));
  bot.pathfinder.stop();
  return [set, arrived, bot.pathfinder.goal, bot.pathfinder.isMoving()];
}"#;
    let (_bot, engine, _dir) = start(&[("wander", skill)]);
    let outcome = block_on(engine.run("wander", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([true, [4, 5, 4], null, false]));
}

#[test]
fn listeners_hear_server_events_while_the_skill_runs() {
    use protocol::BotEvent;
    let skill = r#"
async function listen(bot) {
  const heard = [];
  bot.on("entitySpawn", (entity) => heard.push(`spawn ${entity.name}`));
  const said = await new Promise((resolve) => bot.once("chat", (username, message) => resolve(`${username}: ${message}`)));
  let ticks = 0;
  const counter = () => { ticks += 1; };
  bot.on("physicsTick", counter);
  await bot.waitForTicks(3);
  bot.removeListener("physicsTick", counter);
  return [said, heard, ticks >= 2, bot.listenerCount("chat"), bot.time.timeOfDay, bot.time.day];
}"#;
    let (bot, engine, _dir) = start(&[("listen", skill)]);
    let pusher = bot.clone();
    let feeder = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(200));
        pusher.push_event(BotEvent::EntitySpawn {
            id: 5,
            name: "cow".into(),
            position: protocol::Vec3::default(),
        });
        pusher.push_event(BotEvent::Chat {
            username: Some("alex".into()),
            message: "hi".into(),
        });
    });
    let outcome = block_on(engine.run("listen", vec![], LIMIT)).unwrap();
    feeder.join().unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.result,
        json!(["alex: hi", ["spawn cow"], true, 0, 1000, 1])
    );
}

#[test]
fn a_throwing_listener_fails_the_skill() {
    use protocol::BotEvent;
    let skill = "async function fragile(bot) {\n  bot.on('death', () => { throw new Error('I died'); });\n  await bot.waitForTicks(100);\n}\n";
    let (bot, engine, _dir) = start(&[("fragile", skill), ("say", SAY)]);
    let pusher = bot.clone();
    let feeder = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(200));
        pusher.push_event(BotEvent::Death);
    });
    let outcome = block_on(engine.run("fragile", vec![], LIMIT)).unwrap();
    feeder.join().unwrap();
    let error = outcome.error.expect("the listener's error fails the run");
    assert!(error.message.contains("I died"), "{}", error.message);
    assert_eq!(error.line, Some(2));
    assert!(
        block_on(engine.run("say", vec![json!("next")], LIMIT))
            .unwrap()
            .success
    );
}

#[test]
fn recipes_come_from_the_registry_and_respect_the_inventory() {
    let skill = r#"
async function recipes(bot) {
  const table = bot.recipesAll("crafting_table", null, null);
  const pickaxeInGrid = bot.recipesAll(mcData.itemsByName.wooden_pickaxe.id, null, null).length;
  const pickaxeAtTable = bot.recipesAll("wooden_pickaxe", null, true).length > 0;
  const planks = bot.recipesFor("oak_planks", null, 1, null);
  const tooMany = bot.recipesFor("oak_planks", null, 9, null).length;
  return [table.length > 0, table[0].requiresTable, pickaxeInGrid, pickaxeAtTable, planks.length,
    planks[0]?.delta, tooMany];
}"#;
    let (bot, engine, _dir) = start(&[("recipes", skill)]);
    bot.give(36, "oak_log", 2);
    let outcome = block_on(engine.run("recipes", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.result,
        json!([true, false, 0, true, 1, [{ "id": 134, "count": -1 }, { "id": 36, "count": 4 }], 0])
    );
}

#[test]
fn crafting_uses_ingredients_and_reports_what_is_missing() {
    let skill = r#"
async function craftSome(bot) {
  const [planks] = bot.recipesFor("oak_planks", null, 1, null);
  await bot.craft(planks, 2, null);
  const afterPlanks = [bot.inventory.count("oak_log"), bot.inventory.count("oak_planks")];
  const [pickaxe] = bot.recipesAll("wooden_pickaxe", null, true);
  const errors = [];
  try { await bot.craft(pickaxe, 1, null); } catch (err) { errors.push(err.message); }
  try { await bot.craft(pickaxe, 1, bot.blockAt(new Vec3(0, 4, 0))); } catch (err) { errors.push(err.message); }
  return [afterPlanks, errors];
}"#;
    let (bot, engine, _dir) = start(&[("craftSome", skill)]);
    bot.give(36, "oak_log", 3);
    bot.set_block(BlockPos::new(0, 4, 0), "crafting_table");
    let outcome = block_on(engine.run("craftSome", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result[0], json!([1, 8]));
    let errors = outcome.result[1].as_array().unwrap();
    assert_eq!(
        errors[0],
        "I cannot make wooden_pickaxe because I need: a crafting table nearby"
    );
    let short = errors[1].as_str().unwrap();
    assert!(
        short.starts_with("I cannot make wooden_pickaxe because I need:")
            && short.contains("2 more stick"),
        "{short}"
    );
}

#[test]
fn chests_take_and_give_back_items() {
    let skill = r#"
async function store(bot) {
  const chest = await bot.openContainer(bot.blockAt(new Vec3(1, 5, 0)));
  await chest.deposit("cobblestone", null, 5);
  const stored = chest.containerItems().map((item) => [item.name, item.count]);
  await chest.withdraw(mcData.itemsByName.cobblestone.id, null, 2);
  const found = chest.findContainerItem("cobblestone").count;
  chest.close();
  let closed;
  try { chest.containerItems(); } catch (err) { closed = err.message; }
  return [stored, found, bot.inventory.count("cobblestone"), closed];
}"#;
    let (bot, engine, _dir) = start(&[("store", skill)]);
    bot.set_block(BlockPos::new(1, 5, 0), "chest");
    bot.give(36, "cobblestone", 8);
    let outcome = block_on(engine.run("store", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.result,
        json!([
            [["cobblestone", 5]],
            3,
            5,
            "container: no container is open"
        ])
    );
}

#[test]
fn a_furnace_window_has_input_fuel_and_output_slots() {
    let skill = r#"
async function load(bot) {
  const furnace = await bot.openFurnace(bot.blockAt(new Vec3(1, 5, 0)));
  await furnace.putFuel("coal", null, 1);
  await furnace.putInput("raw_iron", null, 2);
  const slots = [furnace.inputItem()?.name, furnace.inputItem()?.count, furnace.fuelItem()?.name, furnace.outputItem()];
  const taken = await furnace.takeInput();
  furnace.close();
  return [slots, taken.count, bot.inventory.count("raw_iron"), furnace.fuel, furnace.progress];
}"#;
    let (bot, engine, _dir) = start(&[("load", skill)]);
    bot.set_block(BlockPos::new(1, 5, 0), "furnace");
    bot.give(36, "coal", 2);
    bot.give(37, "raw_iron", 3);
    let outcome = block_on(engine.run("load", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.result,
        json!([["raw_iron", 2, "coal", null], 2, 3, 0, 0])
    );
}

#[test]
fn eating_needs_food_and_hunger_and_blocks_can_be_used() {
    let skill = r#"
async function snack(bot) {
  const errors = [];
  try { await bot.consume(); } catch (err) { errors.push(err.message); }
  await bot.equip("bread", "hand");
  try { await bot.consume(); } catch (err) { errors.push(err.message); }
  bot.chat("/food 10");
  await bot.waitForTicks(1);
  await bot.equip("dirt", "hand");
  try { await bot.consume(); } catch (err) { errors.push(err.message); }
  await bot.activateBlock(bot.blockAt(new Vec3(2, 4, 0)));
  return errors;
}"#;
    let (bot, engine, dir) = start(&[("snack", skill)]);
    bot.give(20, "bread", 2);
    bot.give(21, "dirt", 1);
    bot.set_block(BlockPos::new(2, 4, 0), "crafting_table");
    let outcome = block_on(engine.run("snack", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.result,
        json!([
            "cannot eat: the bot holds nothing",
            "cannot eat bread: the bot is not hungry",
            "cannot eat dirt: it is not food"
        ])
    );
    assert_eq!(bot.activated(), vec![BlockPos::new(2, 4, 0)]);

    bot.set_food(10);
    let eat = "async function eat(bot) { await bot.equip('bread', 'hand'); await bot.consume(); return [bot.food, bot.inventory.count('bread')]; }";
    std::fs::write(dir.path().join("eat.js"), eat).unwrap();
    let engine = Engine::start(bot.clone(), SkillLibrary::load_dir(dir.path()).unwrap()).unwrap();
    let outcome = block_on(engine.run("eat", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([20, 1]));
}

#[test]
fn find_blocks_takes_a_predicate_over_blocks() {
    let skill = r#"
async function logs(bot) {
  const found = bot.findBlocks({ matching: (block) => block.name.endsWith("_log"), maxDistance: 16, count: 10 });
  const none = bot.findBlocks({ matching: () => false, maxDistance: 16, count: 10 });
  return [found.length, none.length, bot.findBlock({ matching: (b) => b.name === "stone", maxDistance: 16 }).name];
}"#;
    let (bot, engine, _dir) = start(&[("logs", skill)]);
    bot.set_block(BlockPos::new(1, 4, 0), "oak_log");
    bot.set_block(BlockPos::new(2, 4, 0), "birch_log");
    bot.set_block(BlockPos::new(3, 4, 0), "stone");
    let outcome = block_on(engine.run("logs", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([2, 0, "stone"]));
}

#[test]
fn pvp_hits_until_the_target_dies_and_then_says_so() {
    use protocol::BotEvent;
    let skill = r#"skill({ description: "odyssey format: the plain bot, without Voyager's wrappers" });
async function fight(bot) {
  const zombie = bot.nearestEntity((e) => e.name === "zombie");
  let stopped = 0;
  bot.on("stoppedAttacking", () => { stopped += 1; });
  await bot.pvp.attack(zombie);
  return [stopped, bot.pvp.target];
}"#;
    let (bot, engine, _dir) = start(&[("fight", skill)]);
    bot.add_entity(mob(42, "zombie", 1.0));
    let pusher = bot.clone();
    let killer = std::thread::spawn(move || {
        while pusher.attacked().len() < 3 {
            std::thread::sleep(Duration::from_millis(20));
        }
        pusher.push_event(BotEvent::EntityDead { id: 42 });
    });
    let outcome = block_on(engine.run("fight", vec![], LIMIT)).unwrap();
    killer.join().unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([1, null]));
    let hits = bot.attacked().len();
    assert!(
        (3..=4).contains(&hits),
        "it stops hitting once the target is dead: {hits} hits"
    );
}

/// Skills on the fake world for the resolver: logs to planks to a table, each declaring its
/// provider and also calling it itself when the item is missing.
const GET_LOG: &str = r#"
skill({ yields: [{ item: "oak_log" }], batch: true });
async function getLog(bot, count = 1) {
  for (let i = 0; i < count; i++) {
    const log = bot.findBlock({ matching: mcData.blocksByName.oak_log.id, maxDistance: 16 });
    if (!log) { bot.chat("No oak_log nearby, please explore first"); return; }
    await bot.dig(log);
  }
}"#;
const MAKE_PLANKS: &str = r#"
skill({ requires: [{ item: "oak_log", via: "getLog" }], yields: [{ item: "oak_planks", count: 4 }], batch: true });
async function makePlanks(bot, count = 1) {
  if (bot.inventory.count(mcData.itemsByName.oak_log.id) < count) await getLog(bot, count);
  const [recipe] = bot.recipesFor(mcData.itemsByName.oak_planks.id, null, 1, null);
  await bot.craft(recipe, count, null);
}"#;
const MAKE_TABLE: &str = r#"
skill({ requires: [{ item: "oak_planks", count: 4, via: "makePlanks" }], yields: [{ item: "crafting_table" }] });
async function makeTable(bot) {
  if (bot.inventory.count(mcData.itemsByName.oak_planks.id) < 4) await makePlanks(bot, 1);
  const [recipe] = bot.recipesFor(mcData.itemsByName.crafting_table.id, null, 1, null);
  await bot.craft(recipe, 1, null);
}"#;
const USE_TABLE: &str = r#"
skill({ requires: [{ item: "crafting_table", via: "makeTable", keep: true }] });
async function useTable(bot) {
  if (bot.inventory.count(mcData.itemsByName.crafting_table.id) === 0) await makeTable(bot);
  return bot.inventory.count(mcData.itemsByName.crafting_table.id);
}"#;

fn resolver_world() -> (Arc<FakeBot>, Engine, tempfile::TempDir) {
    start(&[
        ("getLog", GET_LOG),
        ("makePlanks", MAKE_PLANKS),
        ("makeTable", MAKE_TABLE),
        ("useTable", USE_TABLE),
    ])
}

#[test]
fn the_resolver_runs_unmet_prerequisites_once_each_in_order() {
    let (bot, engine, _dir) = resolver_world();
    bot.set_block(BlockPos::new(2, 4, 0), "oak_log");
    bot.set_block(BlockPos::new(3, 4, 0), "oak_log");
    let events = record_events(&engine);
    let run = block_on(engine.run_resolved("useTable", vec![], LIMIT)).unwrap();
    assert!(run.outcome.success, "{:?}", run.outcome.error);
    let ran: Vec<&str> = run.prerequisites.iter().map(|r| r.skill.as_str()).collect();
    assert_eq!(ran, ["getLog", "makePlanks", "makeTable"]);
    let plan = events.lock().unwrap()[0].clone();
    assert_eq!(
        plan["type"], "plan",
        "the plan comes before any run: {plan}"
    );
    let steps: Vec<&str> = plan["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|step| step["skill"].as_str().unwrap())
        .collect();
    assert_eq!(steps, ["getLog", "makePlanks", "makeTable", "useTable"]);
    assert_eq!(run.outcome.result, json!(1));
    // The skills' own fallback calls found their items and did nothing twice: one log dug.
    assert_eq!(
        bot.block_at(BlockPos::new(3, 4, 0)).unwrap().unwrap().name,
        "oak_log"
    );
}

#[test]
fn met_requirements_run_nothing() {
    let (bot, engine, _dir) = resolver_world();
    bot.give(36, "crafting_table", 1);
    let run = block_on(engine.run_resolved("useTable", vec![], LIMIT)).unwrap();
    assert!(
        run.outcome.success && run.prerequisites.is_empty(),
        "{run:?}"
    );
}

#[test]
fn a_failed_prerequisite_fails_the_skill_with_the_chain() {
    let (_bot, engine, _dir) = resolver_world();
    let run = block_on(engine.run_resolved("useTable", vec![], LIMIT)).unwrap();
    let error = run.outcome.error.expect("fails");
    assert_eq!(error.kind, SkillErrorKind::Prerequisite);
    assert_eq!(
        error.message,
        "useTable -> makeTable -> makePlanks -> getLog: No oak_log nearby, please explore first (has 0 of the 1 oak_log needed)"
    );
    assert_eq!(
        run.outcome.chat,
        ["No oak_log nearby, please explore first"]
    );
}

#[test]
fn a_swap_changes_the_next_run_and_keeps_global_state() {
    let dir = tempfile::tempdir().unwrap();
    write_skills(
        dir.path(),
        &[
            (
                "count",
                "async function count(bot) { globalThis.calls = (globalThis.calls ?? 0) + 1; return ['v1', calls]; }",
            ),
            ("old", SAY),
        ],
    );
    let engine = Engine::start(
        Arc::new(FakeBot::new()),
        SkillLibrary::load_dir(dir.path()).unwrap(),
    )
    .unwrap();
    assert_eq!(
        block_on(engine.run("count", vec![], LIMIT)).unwrap().result,
        json!(["v1", 1])
    );
    std::fs::remove_file(dir.path().join("old.js")).unwrap();
    write_skills(
        dir.path(),
        &[(
            "count",
            "async function count(bot) { globalThis.calls += 1; return ['v2', calls]; }",
        )],
    );
    let changed = block_on(engine.swap(SkillLibrary::load_dir(dir.path()).unwrap())).unwrap();
    assert_eq!(
        changed,
        ["count", "say"],
        "the edited skill and the deleted one"
    );
    assert_eq!(
        block_on(engine.run("count", vec![], LIMIT)).unwrap().result,
        json!(["v2", 2])
    );
    let gone = block_on(engine.run("old", vec![json!("x")], LIMIT)).unwrap();
    assert_eq!(gone.error.unwrap().kind, SkillErrorKind::UnknownSkill);
    assert_eq!(engine.library().names().collect::<Vec<_>>(), ["count"]);
}

#[test]
fn a_swap_whose_code_throws_at_load_keeps_the_old_library() {
    let dir = tempfile::tempdir().unwrap();
    write_skills(dir.path(), &[("say", SAY)]);
    let engine = Engine::start(
        Arc::new(FakeBot::new()),
        SkillLibrary::load_dir(dir.path()).unwrap(),
    )
    .unwrap();
    write_skills(
        dir.path(),
        &[(
            "say",
            "throw new Error('boom');\nasync function say(bot) {}",
        )],
    );
    let err = block_on(engine.swap(SkillLibrary::load_dir(dir.path()).unwrap())).unwrap_err();
    assert!(err.to_string().contains("boom"), "{err}");
    assert_eq!(
        engine
            .library()
            .graph
            .skill("say")
            .unwrap()
            .free_names
            .len(),
        0
    );
    assert_eq!(
        block_on(engine.run("say", vec![json!("hey")], LIMIT))
            .unwrap()
            .result,
        json!(3)
    );
}

#[test]
fn fishing_waits_for_the_bite_and_reels_the_catch_in() {
    use protocol::EntityInfo;
    let skill = r#"skill({ description: "odyssey format: the plain bot, without Voyager's wrappers" });
async function fishOnce(bot) {
  await bot.equip("fishing_rod", "hand");
  await bot.fish();
  return bot.inventory.count("cod");
}"#;
    let (bot, engine, _dir) = start(&[("fishOnce", skill)]);
    bot.give(36, "fishing_rod", 1);
    bot.add_entity(EntityInfo {
        health: None,
        biting: Some(true),
        ..mob(7, "fishing_bobber", 3.0)
    });
    let outcome = block_on(engine.run("fishOnce", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!(1));

    let without_rod = "skill({});\nasync function noRod(bot) { await bot.fish(); }";
    let (_bot, engine, _dir) = start(&[("noRod", without_rod)]);
    let outcome = block_on(engine.run("noRod", vec![], LIMIT)).unwrap();
    assert!(
        outcome
            .error
            .unwrap()
            .message
            .contains("holds no fishing_rod")
    );
}

#[test]
fn vehicles_are_steered_and_left() {
    let skill = "async function ride(bot) { await bot.moveVehicle(0, 1); await bot.moveVehicle(-1, 0); await bot.dismount(); }";
    let (bot, engine, _dir) = start(&[("ride", skill)]);
    let outcome = block_on(engine.run("ride", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        bot.vehicle_inputs(),
        ["steer 0 1", "steer -1 0", "dismount"]
    );
}

#[test]
fn the_engine_describes_the_bot_it_gives_skills() {
    let api = Engine::describe_bot().unwrap();
    for member in [
        "chat",
        "dig",
        "fish",
        "moveVehicle",
        "dismount",
        "inventory",
        "pathfinder",
        "entity",
        "on",
    ] {
        assert!(
            api.0.contains_key(member),
            "bot.{member} is described: {:?}",
            api.0.keys()
        );
    }
    let pathfinder = api.0["pathfinder"]
        .as_ref()
        .expect("pathfinder is an object of the bot's own");
    assert!(
        pathfinder.contains("goto") && pathfinder.contains("setGoal"),
        "{pathfinder:?}"
    );
    assert!(!api.0.contains_key("fly"));
    assert!(
        api.0["hawkEye"]
            .as_ref()
            .is_some_and(|members| members.contains("autoAttack"))
    );
}

#[test]
fn timers_call_back_and_can_be_cleared() {
    let skill = r#"
async function timed(bot) {
  const seen = [];
  const cleared = setTimeout(() => seen.push("cleared"), 10);
  clearTimeout(cleared);
  await new Promise((resolve) => setTimeout((word) => { seen.push(word); resolve(); }, 20, "later"));
  let ticks = 0;
  await new Promise((resolve) => {
    const id = setInterval(() => { ticks += 1; if (ticks === 3) { clearInterval(id); resolve(); } }, 5);
  });
  return [seen, ticks];
}"#;
    let (_bot, engine, _dir) = start(&[("timed", skill)]);
    let outcome = block_on(engine.run("timed", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([["later"], 3]));
}

#[test]
fn hawk_eye_aims_above_a_distant_target_and_says_when_it_stops() {
    let skill = r#"
async function oneArrow(bot) {
  await bot.equip("bow", "hand");
  const target = bot.nearestEntity((e) => e.name === "skeleton");
  let stopped = null;
  bot.on("auto_shot_stopped", (entity) => { stopped = entity.id; });
  await bot.hawkEye.oneShot(target, "bow");
  return [bot.entity.pitch > 0.05, stopped];
}"#;
    let (bot, engine, _dir) = start(&[("oneArrow", skill)]);
    bot.give(36, "bow", 1);
    bot.give(9, "arrow", 5);
    bot.add_entity(mob(9, "skeleton", 30.0));
    let outcome = block_on(engine.run("oneArrow", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    // Looking up: at 30 blocks an arrow drops about 2.5 blocks, more than the eyes sit above the target's middle.
    assert_eq!(outcome.result, json!([true, 9]));
}

#[test]
fn the_bot_sleeps_in_a_bed_at_night_only_and_wakes() {
    let skill = r#"skill({ description: "odyssey format: the plain bot, without Voyager's wrappers" });
async function bedtime(bot) {
  const bed = bot.blockAt(new Vec3(1, 0, 0));
  const tried = await bot.sleep(bed).then(() => "slept", (err) => err.message);
  if (!bot.isSleeping) return [tried];
  await bot.wake();
  return [tried, bot.isSleeping];
}"#;
    let (bot, engine, _dir) = start(&[("bedtime", skill)]);
    bot.set_block(BlockPos::new(1, 0, 0), "red_bed");
    let outcome = block_on(engine.run("bedtime", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    // The in-memory bot's clock stands at 1000: morning.
    assert!(
        outcome.result[0].as_str().unwrap().contains("not night"),
        "{}",
        outcome.result
    );
    bot.set_time_of_day(18_000);
    let outcome = block_on(engine.run("bedtime", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.result,
        json!(["slept", false]),
        "asleep, then awake: {:?}",
        outcome.error
    );
}

#[test]
fn items_are_used_on_entities_and_released() {
    use protocol::EntityInfo;
    let skill = r#"
async function useAll(bot) {
  const cow = bot.nearestEntity((e) => e.name === "cow");
  await bot.equip("bucket", "hand");
  await bot.useOn(cow);
  await bot.activateEntity(cow);
  await bot.activateItem();
  await bot.deactivateItem();
  await bot.activateItem(true);
  let missing;
  try { await bot.activateEntity({ id: 99 }); } catch (err) { missing = err.message; }
  return missing;
}"#;
    let (bot, engine, _dir) = start(&[("useAll", skill)]);
    bot.give(36, "bucket", 1);
    bot.give(45, "shield", 1);
    bot.add_entity(EntityInfo {
        health: Some(10.0),
        ..mob(5, "cow", 1.0)
    });
    let outcome = block_on(engine.run("useAll", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert!(
        outcome.result.as_str().unwrap().contains("99"),
        "{}",
        outcome.result
    );
    assert_eq!(
        bot.uses(),
        [
            "interact 5",
            "interact 5",
            "use main bucket",
            "release",
            "use off shield"
        ]
    );
}
