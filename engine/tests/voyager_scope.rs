//! Voyager's evaluation scope on the in-memory bot: what Voyager's and Odyssey's harness puts
//! around the code it evaluates (fail counters, `bot.world`, `bot.save`, `bot.inventoryUsed`,
//! skillLoader's wrapped methods), `console`, and the evaluator's rules for names defined
//! twice and calls to skills that do not exist.

use std::sync::Arc;

use engine::fake_backend::FakeBot;
use engine::{Engine, SkillErrorKind, SkillLibrary};
use protocol::BlockPos;
use serde_json::json;

mod support;

use support::{LIMIT, block_on, mob, start, write_skills};

#[test]
fn the_fail_counters_are_globals_that_start_at_zero_each_run() {
    let skill = r#"
async function failTwice(bot) {
  _craftItemFailCount++;
  _craftItemFailCount++;
  return [_craftItemFailCount, _killMobFailCount, _mineBlockFailCount, _placeItemFailCount, _smeltItemFailCount];
}"#;
    let (_bot, engine, _dir) = start(&[("failTwice", skill)]);
    for _ in 0..2 {
        let outcome = block_on(engine.run("failTwice", vec![], LIMIT)).unwrap();
        assert_eq!(
            outcome.result,
            json!([2, 0, 0, 0, 0]),
            "{:?}",
            outcome.error
        );
    }
}

#[test]
fn bot_world_reads_blocks_as_goals_and_primitives_use_it() {
    let skill = r#"
async function readWorld(bot) {
  const at = new Vec3(2, 0, 0);
  const goal = new GoalLookAtBlock(at, bot.world, {});
  const placing = new GoalPlaceBlock(at.offset(0, 1, 0), bot.world, { range: 5 });
  const breaking = new GoalBreakBlock(2, 0, 0, bot);
  return [bot.world.getBlock(at).name, bot.world.getBlockName(at), goal instanceof Goal, placing.y,
    typeof bot.world.getBlockStateId(at), bot.world.getBlock(new Vec3(2, 1, 0)).name, breaking.kind];
}"#;
    let (bot, engine, _dir) = start(&[("readWorld", skill)]);
    bot.set_block(BlockPos { x: 2, y: 0, z: 0 }, "oak_log");
    let outcome = block_on(engine.run("readWorld", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.result,
        json!([
            "oak_log",
            "oak_log",
            true,
            1,
            "number",
            "air",
            "lookAtBlock"
        ]),
        "{:?}",
        outcome.error
    );
}

#[test]
fn a_goal_of_the_skills_own_is_refused_with_why() {
    let skill = r#"
class GoalAnywhere extends Goal { isEnd() { return true; } }
async function walkAnywhere(bot) { await bot.pathfinder.goto(new GoalAnywhere()); }"#;
    let (_bot, engine, _dir) = start(&[("walkAnywhere", skill)]);
    let error = block_on(engine.run("walkAnywhere", vec![], LIMIT))
        .unwrap()
        .error
        .unwrap();
    assert!(
        error.message.contains("cannot follow GoalAnywhere"),
        "{}",
        error.message
    );
}

#[test]
fn save_emits_an_event_and_inventory_used_counts_main_slots() {
    let skill = r#"
async function saveAndCount(bot) {
  const saved = [];
  bot.on("save", (name) => saved.push(name));
  bot.save("oak_log_mined");
  return { saved, used: bot.inventoryUsed() };
}"#;
    let (bot, engine, _dir) = start(&[("saveAndCount", skill)]);
    bot.give(36, "oak_log", 3);
    bot.give(10, "dirt", 1);
    bot.give(5, "iron_helmet", 1);
    let outcome = block_on(engine.run("saveAndCount", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.result,
        json!({ "saved": ["oak_log_mined"], "used": 2 }),
        "{:?}",
        outcome.error
    );
}

#[test]
fn voyager_format_skills_get_skill_loaders_reach_limit_and_odyssey_format_ones_do_not() {
    let voyager = "async function milkFar(bot) {\n  await bot.useOn(bot.nearestEntity((e) => e.name === \"cow\"));\n}\n";
    let odyssey = "skill({ description: \"uses the cow\" });\nasync function milkAnyway(bot) {\n  await bot.useOn(bot.nearestEntity((e) => e.name === \"cow\"));\n}\n";
    let (bot, engine, _dir) = start(&[("milkFar", voyager), ("milkAnyway", odyssey)]);
    bot.add_entity(mob(7, "cow", 9.0));
    let outcome = block_on(engine.run("milkFar", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.chat,
        ["cow is 9.0 blocks away, too far to use (6 at most)"]
    );
    assert!(bot.uses().is_empty(), "{:?}", bot.uses());
    assert!(
        block_on(engine.run("milkAnyway", vec![], LIMIT))
            .unwrap()
            .success
    );
    assert_eq!(bot.uses().len(), 1, "{:?}", bot.uses());
}

#[test]
fn voyager_fishing_wants_a_rod_in_hand() {
    let skill = "async function fishOnce(bot) { await bot.fish(); return bot.listenerCount(\"chatEvent\"); }";
    let (bot, engine, _dir) = start(&[("fishOnce", skill)]);
    let outcome = block_on(engine.run("fishOnce", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.chat, ["I need to hold a fishing rod to fish"]);
    assert_eq!(bot.said(), ["I need to hold a fishing rod to fish"]);
}

#[test]
fn console_goes_to_the_run_report_never_to_stdout() {
    let skill = r#"
async function chatty(bot) {
  console.log("blocks:", [{ name: "stone", count: 2 }], 3);
  console.warn("careful");
  console.error(new Error("bad thing").message);
  return 1;
}"#;
    let (_bot, engine, _dir) = start(&[("chatty", skill)]);
    let outcome = block_on(engine.run("chatty", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.log,
        [
            "blocks: [{\"name\":\"stone\",\"count\":2}] 3",
            "warn: careful",
            "error: bad thing"
        ]
    );
    assert!(outcome.chat.is_empty());
}

#[test]
fn a_missing_skill_called_in_voyager_format_throws_a_reference_error_at_that_line() {
    let skill = "async function smeltOres(bot, gold) {\n  if (gold) {\n    await smeltAllRawgold(bot);\n  }\n  return \"iron\";\n}\n";
    let (_bot, engine, dir) = start(&[("smeltOres", skill)]);
    let fine = block_on(engine.run("smeltOres", vec![json!(false)], LIMIT)).unwrap();
    assert_eq!(fine.result, json!("iron"), "{:?}", fine.error);
    let error = block_on(engine.run("smeltOres", vec![json!(true)], LIMIT))
        .unwrap()
        .error
        .unwrap();
    assert_eq!(error.kind, SkillErrorKind::Threw);
    assert!(
        error.message.contains("smeltAllRawgold"),
        "{}",
        error.message
    );
    let file = std::fs::canonicalize(dir.path())
        .unwrap()
        .join("smeltOres.js");
    assert_eq!(error.file.as_deref(), Some(file.to_str().unwrap()));
    assert_eq!(error.line, Some(3));
}

#[test]
fn the_newest_version_of_a_name_runs_and_a_reload_keeps_it_that_way() {
    let dir = tempfile::tempdir().unwrap();
    let code = dir.path().join("skill/code");
    std::fs::create_dir_all(&code).unwrap();
    let version = |n: u32| format!("async function craftAxe(bot) {{ return {n}; }}\n");
    write_skills(
        &code,
        &[
            ("craftAxe", &version(1)),
            ("craftAxeV2", &version(2)),
            ("craftAxeV10", &version(10)),
        ],
    );
    let library = SkillLibrary::load_dir(dir.path()).unwrap();
    assert_eq!(library.sources[0].skills, 1);
    let engine = Engine::start(Arc::new(FakeBot::new()), library).unwrap();
    assert_eq!(
        block_on(engine.run("craftAxe", vec![], LIMIT))
            .unwrap()
            .result,
        json!(10)
    );

    // Editing an older version does not bring it back over the newest.
    write_skills(&code, &[("craftAxeV2", &version(20))]);
    let changed = block_on(
        engine.swap(SkillLibrary::reload(&[dir.path().into()], &engine.library()).unwrap()),
    )
    .unwrap();
    assert_eq!(changed, ["craftAxe"]);
    assert_eq!(
        block_on(engine.run("craftAxe", vec![], LIMIT))
            .unwrap()
            .result,
        json!(10)
    );
    // Deleting the newest makes the one before it active.
    std::fs::remove_file(code.join("craftAxeV10.js")).unwrap();
    block_on(engine.swap(SkillLibrary::reload(&[dir.path().into()], &engine.library()).unwrap()))
        .unwrap();
    assert_eq!(
        block_on(engine.run("craftAxe", vec![], LIMIT))
            .unwrap()
            .result,
        json!(20)
    );
}

#[test]
fn a_file_broken_by_an_edit_keeps_its_last_good_version() {
    let dir = tempfile::tempdir().unwrap();
    write_skills(
        dir.path(),
        &[
            ("one", "async function one(bot) { return 1; }\n"),
            ("two", "async function two(bot) { return 2; }\n"),
        ],
    );
    let engine = Engine::start(
        Arc::new(FakeBot::new()),
        SkillLibrary::load_dir(dir.path()).unwrap(),
    )
    .unwrap();
    write_skills(
        dir.path(),
        &[
            ("one", "async function one(bot) {\n  return (;\n}\n"),
            ("two", "async function two(bot) { return 22; }\n"),
        ],
    );
    let library = SkillLibrary::reload(&[dir.path().into()], &engine.library()).unwrap();
    let errors: Vec<String> = library.errors().map(ToString::to_string).collect();
    assert!(
        errors.len() == 1 && errors[0].contains("one.js:2: error:"),
        "{errors:?}"
    );
    assert_eq!(block_on(engine.swap(library)).unwrap(), ["two"]);
    assert_eq!(
        block_on(engine.run("one", vec![], LIMIT)).unwrap().result,
        json!(1)
    );
    assert_eq!(
        block_on(engine.run("two", vec![], LIMIT)).unwrap().result,
        json!(22)
    );
}

#[test]
fn an_entity_is_one_object_while_in_view_and_entity_gone_hands_back_that_object() {
    let skill = r#"
async function watchCow(bot) {
  const cow = bot.nearestEntity((e) => e.name === "cow");
  const again = bot.nearestEntity((e) => e.name === "cow");
  const listed = Object.values(bot.entities).find((e) => e.name === "cow");
  const gone = new Promise((resolve) => bot.on("entityGone", (e) => resolve(e === cow)));
  return { same: cow === again && cow === listed, goneIsTheSame: await gone };
}"#;
    let (bot, engine, _dir) = start(&[("watchCow", skill)]);
    bot.add_entity(mob(7, "cow", 3.0));
    let pusher = bot.clone();
    let feeder = std::thread::spawn(move || {
        std::thread::sleep(std::time::Duration::from_millis(200));
        pusher.push_event(protocol::BotEvent::EntityGone {
            id: 7,
            name: "cow".into(),
        });
    });
    let outcome = block_on(engine.run("watchCow", vec![], LIMIT)).unwrap();
    feeder.join().unwrap();
    assert_eq!(
        outcome.result,
        json!({ "same": true, "goneIsTheSame": true }),
        "{:?}",
        outcome.error
    );
}

#[test]
fn voyager_pvp_attack_resolves_once_the_attack_starts() {
    let skill = r#"
async function startFight(bot) {
  const zombie = bot.nearestEntity((e) => e.name === "zombie");
  await bot.pvp.attack(zombie);
  const attacking = bot.pvp.target === zombie;
  bot.pvp.stop();
  return { attacking, after: bot.pvp.target };
}"#;
    let (bot, engine, _dir) = start(&[("startFight", skill)]);
    bot.add_entity(mob(9, "zombie", 2.0));
    let outcome = block_on(engine.run("startFight", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.result,
        json!({ "attacking": true, "after": null }),
        "{:?}",
        outcome.error
    );
}

#[test]
fn collect_block_walks_onto_a_dropped_item_and_waits_for_the_pickup() {
    use engine::ops::prelude::*;
    let skill = r#"
async function pickUp(bot) {
  const drop = bot.nearestEntity((e) => e.name === "item");
  await bot.collectBlock.collect(drop);
  return { at: bot.entity.position.floored().toArray(), stillThere: Boolean(bot.entities[drop.id]) };
}"#;
    let (bot, engine, _dir) = start(&[("pickUp", skill)]);
    bot.add_entity(mob(11, "item", 5.0));
    let picker = bot.clone();
    let pickup = std::thread::spawn(move || {
        // The server hands the item over once the bot stands on it.
        while picker.position().unwrap().x < 5.0 {
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
        picker.remove_entity(11);
    });
    let outcome = block_on(engine.run("pickUp", vec![], LIMIT)).unwrap();
    pickup.join().unwrap();
    assert_eq!(
        outcome.result,
        json!({ "at": [5, 0, 0], "stillThere": false }),
        "{:?}",
        outcome.error
    );
}
