//! `odyssey bench tasks` as a user runs it: the results file it writes parses back into the
//! same results, naming what they ran on.

use agent::programmatic::Results;

use crate::support::odyssey;

#[test]
fn the_programmatic_benchmark_writes_results_that_parse_back() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("tasks.json");
    let output = odyssey(&["bench", "tasks", "--runs", "1", "--first-seed", "3", "--tasks", "crafting-table", "--json", json.to_str().unwrap()]);
    let table = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{table}\n{}", String::from_utf8_lossy(&output.stderr));
    let results: Results = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(results.seeds, [3]);
    assert_eq!(results.runs.len(), 1);
    assert!(results.runs[0].success, "{:?}", results.runs[0]);
    assert!(!results.commit.is_empty() && !results.model.is_empty() && results.server.contains("26.1"));
    let row = &results.summary[0];
    assert_eq!((row.task.as_str(), row.runs, row.successes), ("crafting table", 1, 1));
    assert!(table.starts_with("| Task | Time (min) | 2min | 5min | 10min | 15min |"), "{table}");
    assert!(table.contains("| crafting table | "), "{table}");
}
