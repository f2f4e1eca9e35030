//! `odyssey bench tasks|farming|combat|explore` as a user runs them: the agent's embedded planner on
//! fresh worlds (the default, vanilla-like, for the crafting table's runs; the generated world
//! where a test pins what that world holds); each results file parses back and names what it
//! ran on.

use agent::benchmark::{Provenance, combat, exploration, farming, programmatic};

use crate::support::odyssey;

/// Runs `odyssey bench ARGS --json FILE` and reads the file back.
fn bench<T: serde::de::DeserializeOwned>(args: &[&str]) -> (T, String) {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("results.json");
    let mut all = vec!["bench"];
    all.extend(args);
    all.extend(["--json", json.to_str().unwrap()]);
    let output = odyssey(&all);
    let table = String::from_utf8_lossy(&output.stdout).to_string();
    assert!(
        output.status.success(),
        "{table}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    (
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap(),
        table,
    )
}

fn assert_named(provenance: &Provenance, seeds: &[i64]) {
    assert_eq!(provenance.seeds, seeds);
    assert!(!provenance.commit.is_empty() && provenance.server.contains("26.1"));
    assert_eq!(provenance.model, "none: the embedded planner");
}

#[test]
fn the_programmatic_benchmark_writes_results_that_parse_back() {
    let (results, table): (programmatic::Results, _) = bench(&[
        "tasks",
        "--runs",
        "1",
        "--first-seed",
        "3",
        "--tasks",
        "crafting-table",
    ]);
    assert_named(&results.provenance, &[3]);
    assert!(
        results.provenance.server.contains("vanilla worlds"),
        "the default world: {}",
        results.provenance.server
    );
    assert_eq!(results.runs.len(), 1);
    assert!(results.runs[0].success, "{:?}", results.runs[0]);
    assert_eq!(results.runs[0].llm_calls, 0);
    let row = &results.summary[0];
    assert_eq!(
        (row.task.as_str(), row.runs, row.successes),
        ("crafting table", 1, 1)
    );
    assert!(
        table.starts_with("| Task | Time (min) | 2min | 5min | 10min | 15min |"),
        "{table}"
    );
    assert!(table.contains("| crafting table | "), "{table}");
}

#[test]
fn the_programmatic_benchmark_runs_through_an_odyssey_format_library() {
    let fixtures = format!("{}/../tests/fixtures/libraries", env!("CARGO_MANIFEST_DIR"));
    let (primitives, library) = (
        format!("{fixtures}/control_primitives"),
        format!("{fixtures}/odyssey"),
    );
    let (results, table): (programmatic::Results, _) = bench(&[
        "tasks",
        "--runs",
        "1",
        "--first-seed",
        "3",
        "--tasks",
        "wooden-tool",
        "--world",
        "generated",
        "--skills",
        &primitives,
        "--skills",
        &library,
    ]);
    assert!(results.runs[0].success, "{:?}", results.runs[0]);
    assert_eq!(results.provenance.skills, [primitives, library]);
    assert!(
        table.contains("| wooden tool | ") && table.contains("skills: "),
        "{table}"
    );
}

/// `--server` with `--parallel 2`: two runs at once on one server, each a bot of its own reset
/// far from the other's (the same name twice would kick the first bot off).
#[test]
fn parallel_runs_on_one_server_play_as_bots_of_their_own() {
    let server = agent::session::bundled_server::BundledServer::start_generated(4).unwrap();
    let (results, _): (programmatic::Results, _) = bench(&[
        "tasks",
        "--runs",
        "2",
        "--tasks",
        "crafting-table",
        "--server",
        &server.address(),
        "--parallel",
        "2",
    ]);
    assert!(
        results.provenance.server.starts_with(&server.address()),
        "{}",
        results.provenance.server
    );
    let outcomes: Vec<(i64, bool)> = results
        .runs
        .iter()
        .map(|run| (run.seed, run.success))
        .collect();
    assert_eq!(outcomes, [(1, true), (2, true)], "{:#?}", results.runs);
}

#[test]
fn the_farming_benchmark_runs_its_tasks_and_names_what_the_server_leaves_out() {
    let (results, table): (farming::Results, _) = bench(&[
        "farming",
        "--world",
        "generated",
        "--runs",
        "1",
        "--first-seed",
        "2",
        "--tasks",
        "collect-seeds,make-sugar,hoe-farmland",
    ]);
    assert_named(&results.provenance, &[2]);
    let done: Vec<(&str, bool)> = results
        .runs
        .iter()
        .map(|run| (run.task.as_str(), run.success))
        .collect();
    assert_eq!(
        done,
        [
            ("collect seeds", true),
            ("make sugar", true),
            ("hoe farmland", true)
        ],
        "{:#?}",
        results.runs
    );
    assert!(
        results
            .provenance
            .not_emulated
            .iter()
            .any(|gap| gap.contains("animals neither wander"))
    );
    assert!(
        table.starts_with("| Task | Success | Time (min) | LLM calls |"),
        "{table}"
    );
    assert!(
        table.contains("| make sugar | 100.0% |")
            && table.contains("not emulated by this server: "),
        "{table}"
    );
}

#[test]
fn the_exploration_benchmark_draws_its_curves() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("curves.svg");
    let (results, table): (exploration::Results, _) = bench(&[
        "explore",
        "--world",
        "generated",
        "--runs",
        "1",
        "--first-seed",
        "4",
        "--iterations",
        "3",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_named(&results.provenance, &[4]);
    let progress = &results.runs[0].progress;
    assert_eq!(progress.len(), 3, "{:#?}", results.runs[0]);
    assert!(
        progress
            .windows(2)
            .all(|pair| pair[1].distinct_items >= pair[0].distinct_items
                && pair[1].distance >= pair[0].distance)
    );
    assert!(progress[2].distinct_items >= 2, "{progress:?}");
    assert!(
        progress[2].recipes_unlocked > 0,
        "what the bot gathered unlocked recipes: {progress:?}"
    );
    assert!(
        progress
            .windows(2)
            .all(|pair| pair[1].recipes_unlocked >= pair[0].recipes_unlocked)
    );
    assert!(
        results
            .provenance
            .not_emulated
            .iter()
            .any(|gap| gap.contains("advancements"))
    );
    assert!(
        table.starts_with("| Iteration | Distinct items | Items crafted | Recipes unlocked | Advancements | Distance (blocks) |"),
        "{table}"
    );
    let drawn = std::fs::read_to_string(&svg).unwrap();
    assert!(drawn.starts_with("<svg") && drawn.contains("seed 4: distinct items"));
}

#[test]
fn the_combat_benchmark_prepares_builds_the_arena_and_fights() {
    let (results, table): (combat::Results, _) = bench(&[
        "combat",
        "--world",
        "generated",
        "--runs",
        "1",
        "--first-seed",
        "6",
        "--tasks",
        "1-zombie",
        "--rounds",
        "2",
    ]);
    assert_named(&results.provenance, &[6]);
    let run = &results.runs[0];
    assert!(run.success, "{run:#?}");
    // Rounds stop at the first won.
    assert!(
        run.rounds.iter().rev().skip(1).all(|round| !round.success),
        "{run:#?}"
    );
    let round = run.rounds.last().unwrap();
    assert_eq!(round.kills, [("zombie".to_string(), true)]);
    assert!(
        round.equipment.contains(&"stone_sword".to_string()),
        "{round:?}"
    );
    assert!(
        round.health > 0.0 && round.health < 20.0,
        "the monsters fought back: {round:?}"
    );
    assert!(
        results
            .provenance
            .not_emulated
            .iter()
            .any(|gap| gap.contains("no pathfinding"))
    );
    assert!(
        table.starts_with("| Task | Success | Health left | Time (min) | LLM calls | Rounds |"),
        "{table}"
    );
    assert!(table.contains("| 1 zombie | 100.0% |"), "{table}");
}

#[test]
fn a_suite_stopped_by_ctrl_c_keeps_its_finished_runs_resume_completes_it_and_parallel_shards_merge_alike()
 {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("results.json");
    let args = |resume: bool| {
        let mut args = vec![
            "bench",
            "tasks",
            "--runs",
            "3",
            "--tasks",
            "crafting-table",
            "--json",
            json.to_str().unwrap(),
        ];
        if resume {
            args.push("--resume");
        }
        args.into_iter().map(str::to_string).collect::<Vec<_>>()
    };
    let recorded = || -> Option<programmatic::Results> {
        serde_json::from_str(&std::fs::read_to_string(&json).ok()?).ok()
    };
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_odyssey"))
        .args(args(false))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    crate::support::wait_until(
        "the first run is recorded",
        std::time::Duration::from_secs(300),
        || recorded().is_some_and(|results| !results.runs.is_empty()),
    );
    let interrupt = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(interrupt.success());
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("--resume to go on"), "{stderr}");
    let kept = recorded().expect("the results file is whole");
    assert!((1..3).contains(&kept.runs.len()), "{:?}", kept.runs);
    let table = String::from_utf8_lossy(&output.stdout);
    assert!(
        table.contains("| crafting table | "),
        "the table of what finished: {table}"
    );

    let refused = odyssey(&args(false).iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("give --resume"));

    let resumed = odyssey(&args(true).iter().map(String::as_str).collect::<Vec<_>>());
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    let done = recorded().unwrap();
    let seeds: Vec<i64> = done.runs.iter().map(|run| run.seed).collect();
    assert_eq!(seeds, [1, 2, 3]);
    assert_eq!(
        done.runs[..kept.runs.len()],
        kept.runs[..],
        "recorded runs are not run again"
    );
    assert_eq!(done.summary[0].runs, 3);

    // The same suite in two shards, the first playing its two runs at once, merged: the same
    // runs in the same order with the same outcomes as the sequential suite.
    let shard = |name: &str, extra: &[&str]| {
        let path = dir.path().join(name);
        let mut args = vec!["bench", "tasks", "--runs", "3", "--tasks", "crafting-table"];
        args.extend(extra);
        args.extend(["--json", path.to_str().unwrap()]);
        let output = odyssey(&args);
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        let part: programmatic::Results =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        (path, part)
    };
    let (first, part) = shard("shard1.json", &["--shard", "1/2", "--parallel", "2"]);
    assert_eq!(
        part.runs.iter().map(|run| run.seed).collect::<Vec<_>>(),
        [1, 3]
    );
    let (second, part) = shard("shard2.json", &["--shard", "2/2"]);
    assert_eq!(
        part.runs.iter().map(|run| run.seed).collect::<Vec<_>>(),
        [2]
    );
    let merged_path = dir.path().join("merged.json");
    let merged = odyssey(&[
        "bench",
        "merge",
        second.to_str().unwrap(),
        first.to_str().unwrap(),
        "--json",
        merged_path.to_str().unwrap(),
    ]);
    assert!(
        merged.status.success(),
        "{}",
        String::from_utf8_lossy(&merged.stderr)
    );
    assert!(String::from_utf8_lossy(&merged.stdout).contains("| crafting table | "));
    let merged: programmatic::Results =
        serde_json::from_str(&std::fs::read_to_string(&merged_path).unwrap()).unwrap();
    let outcome = |results: &programmatic::Results| -> Vec<(String, i64, bool)> {
        results
            .runs
            .iter()
            .map(|run| (run.task.clone(), run.seed, run.success))
            .collect()
    };
    assert_eq!(outcome(&merged), outcome(&done));
    assert_eq!(merged.provenance, done.provenance);
    assert_eq!(
        (merged.summary[0].runs, merged.summary[0].successes),
        (done.summary[0].runs, done.summary[0].successes)
    );
    for (parallel, sequential) in merged.runs.iter().zip(&done.runs) {
        eprintln!(
            "seed {}: {:.1} s sharded, {:.1} s sequential",
            parallel.seed, parallel.seconds, sequential.seconds
        );
    }
}
