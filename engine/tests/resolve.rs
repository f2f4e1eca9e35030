//! The resolver: prerequisites planned from the graph and run before a skill.

use std::sync::Arc;

use engine::fake_backend::FakeBot;
use engine::ops::prelude::*;
use engine::{Engine, SkillErrorKind};
use protocol::BlockPos;
use serde_json::json;

mod support;

use support::{LIMIT, block_on, record_events, start};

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
