//! The skill graph as a user inspects it (`odyssey check`, `graph`, `plan`) and as the resolver
//! uses it: mineDiamond from an empty inventory on the vanilla-like world.

use std::io::Write;
use std::process::{Command, Stdio};

use agent::session::bundled_server::BundledServer;

use crate::support::{count_of, exec_report, odyssey, skill_folder};

/// The chain below mineDiamond, providers first, each once.
const MINE_DIAMOND_CHAIN: [&str; 13] = [
    "mineWoodLog",
    "craftWoodenPlanks",
    "craftSticks",
    "craftCraftingTable",
    "craftWoodenPickaxe",
    "mineCobblestone",
    "craftStonePickaxe",
    "mineIronOre",
    "mineCoalOre",
    "craftFurnace",
    "smeltAllRawIron",
    "craftIronPickaxe",
    "mineDiamond",
];

fn stdout(output: &std::process::Output) -> String {
    assert!(
        output.status.success(),
        "odyssey failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout.clone()).unwrap()
}

fn planned_skills(args: &[&str]) -> Vec<String> {
    let plan: serde_json::Value = serde_json::from_str(&stdout(&odyssey(args))).unwrap();
    plan["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|step| step["skill"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn the_bundled_library_checks_clean() {
    let report = stdout(&odyssey(&["check"]));
    assert!(
        report.trim_end().ends_with(": 0 errors, 0 notes"),
        "{report}"
    );
}

#[test]
fn check_reports_a_broken_folder_with_file_and_line() {
    let skills = skill_folder(&[
        (
            "a",
            "skill({ requires: [{ item: \"x\", via: \"b\" }] });\nasync function a(bot) { await b(bot); }\n",
        ),
        (
            "b",
            "skill({ requires: [{ item: \"y\", via: \"a\" }] });\nasync function b(bot) {\n  await a(bot);\n  await mineBlok(bot);\n}\n",
        ),
    ]);
    let output = odyssey(&["check", "--skills", skills.path().to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(1));
    let report = String::from_utf8(output.stdout).unwrap();
    assert!(
        report.contains("a.js:2: error: dependency cycle: a -> b -> a"),
        "{report}"
    );
    assert!(
        report.contains(
            "b.js:4: error: b calls mineBlok, which is neither a skill nor a global function"
        ),
        "{report}"
    );
}

#[test]
fn plan_from_an_empty_inventory_lists_the_whole_chain_once_each() {
    assert_eq!(
        planned_skills(&["plan", "mineDiamond", "--json"]),
        MINE_DIAMOND_CHAIN
    );
}

#[test]
fn plan_with_a_stone_pickaxe_drops_the_wooden_part() {
    let inventory = tempfile::NamedTempFile::new().unwrap();
    std::fs::write(inventory.path(), r#"{"stone_pickaxe": 1}"#).unwrap();
    let planned = planned_skills(&[
        "plan",
        "mineDiamond",
        "--json",
        "--inventory",
        inventory.path().to_str().unwrap(),
    ]);
    let expected: Vec<&str> = MINE_DIAMOND_CHAIN
        .into_iter()
        .filter(|skill| !["craftWoodenPickaxe", "craftStonePickaxe"].contains(skill))
        .collect();
    assert_eq!(planned, expected);
}

#[test]
fn the_dot_export_renders_with_graphviz() {
    let dot = stdout(&odyssey(&["graph", "mineDiamond", "--format", "dot"]));
    let mut graphviz = Command::new("dot")
        .arg("-Tsvg")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("graphviz's dot is installed (scripts/setup installs it)");
    graphviz
        .stdin
        .take()
        .unwrap()
        .write_all(dot.as_bytes())
        .unwrap();
    let svg = graphviz.wait_with_output().unwrap();
    assert!(svg.status.success());
    let svg = String::from_utf8(svg.stdout).unwrap();
    for skill in MINE_DIAMOND_CHAIN {
        assert!(
            svg.contains(&format!(">{skill}</text>")),
            "{skill} is drawn"
        );
    }
}

/// The embedded planner (no language model) maps the goal's item to mineDiamond through the
/// graph, and the resolver runs its chain from an empty inventory, on the vanilla-like world:
/// trees of its biome, iron at vanilla's heights, diamonds some 110 blocks below the surface
/// (dug down to y -50, where vanilla's diamonds are most common, above the lava of the caves
/// below -54). The other tests of the chain's skills play on the generated world.
#[test]
fn the_embedded_planner_obtains_a_diamond_on_the_vanilla_world_with_one_crafting_table() {
    let server = BundledServer::start_in(
        &BundledServer::default_dir(),
        agent::session::bundled_server::World::Vanilla { seed: 3 },
    )
    .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("trace.jsonl");
    let trace_arg = trace.display().to_string();
    let output = odyssey(&[
        "run",
        "--goal",
        "obtain a diamond",
        "--server",
        &server.address(),
        "--username",
        "miner",
        "--trace",
        &trace_arg,
        // Seven minutes alone in a debug build; the tests run three at a time.
        "--task-timeout",
        "1800",
    ]);
    let summary: serde_json::Value =
        serde_json::from_slice(&output.stdout).expect("a JSON summary");
    assert!(
        output.status.success(),
        "{summary:#}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(summary["goal_met"], true);
    assert_eq!(
        summary["completed"],
        serde_json::json!(["obtain 1 diamond"])
    );
    assert_eq!(summary["final_inventory"]["diamond"], 1);
    assert_eq!(
        summary["final_inventory"]["crafting_table"], 1,
        "one table made, carried from craft to craft"
    );
    let lines = crate::support::json_lines(&trace);
    let iteration = lines
        .iter()
        .find(|line| line["event"] == "iteration")
        .unwrap();
    assert_eq!(iteration["choice"]["skill"], "mineDiamond");
    assert_eq!(iteration["choice"]["chosen_by"], "planner");
    let report = &iteration["run"];
    let ran: Vec<&str> = report["prerequisites"]
        .as_array()
        .unwrap()
        .iter()
        .map(|run| run["skill"].as_str().unwrap())
        .collect();
    assert_eq!(
        ran,
        MINE_DIAMOND_CHAIN[..12],
        "each prerequisite once, in order"
    );
    assert!(
        iteration["observation"]["inventory"]
            .as_object()
            .unwrap()
            .is_empty()
    );
    let tables_made = report["chat"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|line| *line == "I crafted 1 crafting_table")
        .count();
    assert_eq!(tables_made, 1, "{report:#}");
}

fn voyager_folder() -> String {
    format!(
        "{}/../tests/fixtures/voyager-skills",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn a_voyager_folder_loads_beside_ours_and_runs_unchanged() {
    let list = stdout(&odyssey(&[
        "skills",
        "list",
        "--skills",
        graph::builtin::DIR,
        "--skills",
        &voyager_folder(),
    ]));
    let line = list
        .lines()
        .find(|line| line.starts_with("digTwoAndMineOne "))
        .expect("listed");
    assert!(
        line.contains("voyager") && line.contains("Digs the two blocks under"),
        "{line}"
    );

    let server = BundledServer::start().unwrap();
    let output = odyssey(&[
        "exec",
        "digTwoAndMineOne",
        "--server",
        &server.address(),
        "--username",
        "voyager",
        "--skills",
        graph::builtin::DIR,
        "--skills",
        &voyager_folder(),
    ]);
    let report = exec_report(&output);
    assert!(output.status.success(), "{report:#}");
    assert_eq!(
        report["result"],
        serde_json::json!({ "dug": ["grass_block", "grass_block"], "mined": 1 })
    );
    assert_eq!(report["chat"][0], "I dug grass_block and grass_block");
    let dirt = count_of(&report["inventory_after"], "dirt");
    // mineBlock picks its drop up; bot.dig alone does not walk to the drops, as in Mineflayer.
    assert!(dirt >= 1, "{report:#}");
}
