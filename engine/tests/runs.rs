//! Running skills on the in-memory bot: results, chat, errors at their lines, the engine's events, timers and the sandbox.

use engine::{Engine, SkillErrorKind};
use protocol::BlockPos;
use serde_json::json;

mod support;

use support::{LIMIT, SAY, block_on, record_events, result_of, start};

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
fn the_global_scope_has_no_temporal_as_on_node() {
    // The patched v8x leaves its Temporal polyfill out (third_party/v8x/PATCHED.md): Node.js,
    // which Mineflayer's and Voyager's skills are written for, has none either.
    let probe = "async function probe(bot) { return [typeof Temporal, typeof Date.prototype.toTemporalInstant, typeof Intl]; }";
    let (_bot, engine, _dir) = start(&[("probe", probe)]);
    assert_eq!(
        result_of(&engine, "probe"),
        json!(["undefined", "undefined", "object"])
    );
}

#[test]
fn a_skill_function_gives_its_source() {
    // The patched QuickJS keeps no source text for the engine's own `ext:` modules (the `bot`
    // API's functions print as built-ins), but a skill's functions, nested or not, keep theirs.
    let probe = "async function probe(bot) {\n  const twice = (n) => n * 2;\n  return [String(twice), String(probe).split('\\n')[0], String(bot.chat).includes('[native code]')];\n}";
    let (_bot, engine, _dir) = start(&[("probe", probe)]);
    assert_eq!(
        result_of(&engine, "probe"),
        json!(["(n) => n * 2", "async function probe(bot) {", true])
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
