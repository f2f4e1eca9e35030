//! Skill libraries in Voyager's and Odyssey's own layouts and style, loaded from their roots
//! and run unchanged (the fixtures in `tests/fixtures/libraries/`).

use crate::support::{count_of, exec_report, odyssey, skill_folder};

fn library(path: &str) -> String {
    format!(
        "{}/../tests/fixtures/libraries/{path}",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn check_says_what_each_root_holds_and_notes_what_voyagers_evaluator_allows() {
    let output = odyssey(&[
        "check",
        "--skills",
        &library("control_primitives"),
        "--skills",
        &library("odyssey"),
    ]);
    let (out, err) = (
        String::from_utf8_lossy(&output.stdout).into_owned(),
        stderr(&output),
    );
    assert!(output.status.success(), "{out}\n{err}");
    assert!(err.contains("odyssey: 9 skills from ") && err.contains("control_primitives (a folder of skill files; voyager format), descriptions found for 0"), "{err}");
    assert!(err.contains("(an Odyssey skill/ root: primitive/, compositional/; voyager format), descriptions found for 17"), "{err}");
    assert!(
        out.contains("note: equipArmor is defined again here; this definition replaces the one at"),
        "{out}"
    );
    assert!(
        out.contains(
            "smeltRawIron calls smeltRawGlod, which is neither a skill nor a global function"
        ),
        "{out}"
    );
    assert!(
        out.ends_with("27 skills in 26 files: 0 errors, 2 notes\n"),
        "{out}"
    );

    // The graph's edges are the calls found in the bodies: mineDiamond's chain.
    let tree = String::from_utf8_lossy(
        &odyssey(&[
            "graph",
            "mineDiamond",
            "--skills",
            &library("control_primitives"),
            "--skills",
            &library("odyssey"),
        ])
        .stdout,
    )
    .into_owned();
    for skill in [
        "craftIronPickaxe",
        "smeltRawIron",
        "smeltItem",
        "craftStonePickaxe",
        "mineCobblestone",
        "craftWoodenPickaxe",
        "mineWoodLog",
    ] {
        assert!(tree.contains(skill), "{skill} missing from\n{tree}");
    }
    let listed = String::from_utf8_lossy(
        &odyssey(&[
            "skills",
            "list",
            "--skills",
            &library("control_primitives"),
            "--skills",
            &library("odyssey"),
        ])
        .stdout,
    )
    .into_owned();
    let furnace = listed
        .lines()
        .find(|line| line.starts_with("craftFurnace "))
        .expect("listed");
    assert!(
        furnace.contains("voyager") && furnace.contains("Craft a furnace from eight cobblestone"),
        "{furnace}"
    );
}

#[test]
fn a_folder_with_no_skills_is_an_error_not_an_empty_library() {
    let empty = tempfile::tempdir().unwrap();
    std::fs::create_dir(empty.path().join("vectordb")).unwrap();
    let output = odyssey(&["check", "--skills", empty.path().to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("no skills found"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn a_broken_file_is_reported_and_the_rest_of_the_library_runs() {
    let skills = skill_folder(&[
        ("broken", "async function broken(bot) {\n  return (;\n}\n"),
        (
            "hello",
            "async function hello(bot) {\n  console.log('to the log, not stdout');\n  bot.chat('hello');\n  return 1;\n}\n",
        ),
    ]);
    let output = odyssey(&[
        "exec",
        "hello",
        "--skills",
        skills.path().to_str().unwrap(),
        "--no-prerequisites",
    ]);
    let report = exec_report(&output);
    assert!(output.status.success(), "{report:#}\n{}", stderr(&output));
    assert_eq!(report["log"], serde_json::json!(["to the log, not stdout"]));
    let err = stderr(&output);
    assert!(
        err.contains("broken.js:2: error:") && err.contains("1 files left out for their errors"),
        "{err}"
    );
    assert!(
        err.contains("odyssey::skill") && err.contains("hello: to the log, not stdout"),
        "{err}"
    );

    let check = odyssey(&["check", "--skills", skills.path().to_str().unwrap()]);
    assert_eq!(
        check.status.code(),
        Some(1),
        "check still fails on an error"
    );
}

/// `odyssey exec SKILL` on the generated world of seed 5 with the control primitives and
/// `library`; the report of a run that succeeded.
fn exec_with(library_root: &str, skill: &str, username: &str) -> serde_json::Value {
    let (primitives, root) = (library("control_primitives"), library(library_root));
    let args = [
        "exec",
        skill,
        "--world",
        "generated",
        "--seed",
        "5",
        "--timeout",
        "600",
        "--username",
        username,
    ];
    let output = odyssey(&[&args[..], &["--skills", &primitives, "--skills", &root]].concat());
    let report = exec_report(&output);
    assert!(output.status.success(), "{report:#}");
    report
}

#[test]
fn a_voyager_trial_runs_its_newest_version() {
    let report = exec_with("voyager-trial", "craftCraftingTable", "trial");
    assert_eq!(
        report["result"], 2,
        "craftCraftingTableV2.js is the version that runs: {report:#}"
    );
    assert_eq!(
        count_of(&report["inventory_after"], "crafting_table"),
        1,
        "{report:#}"
    );
    // mineBlock's console.log went to the report's log, and stdout held only the report.
    let log = report["log"].as_array().unwrap();
    assert!(
        log.iter()
            .any(|line| line.as_str().unwrap().starts_with("mineBlock ")),
        "{report:#}"
    );
}

#[test]
fn an_odyssey_library_makes_a_stone_pickaxe_from_nothing_unchanged() {
    let report = exec_with("odyssey/skill", "craftStonePickaxe", "original");
    assert_eq!(
        count_of(&report["inventory_before"], "*"),
        0,
        "from an empty inventory"
    );
    assert_eq!(
        count_of(&report["inventory_after"], "stone_pickaxe"),
        1,
        "{report:#}"
    );
    let chat: Vec<&str> = report["chat"]
        .as_array()
        .unwrap()
        .iter()
        .map(|line| line.as_str().unwrap())
        .collect();
    assert!(
        chat.contains(&"Crafted a wooden pickaxe.") && chat.contains(&"Crafted a stone pickaxe."),
        "{chat:#?}"
    );
}
