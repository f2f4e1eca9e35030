//! `odyssey bench tasks`: the paper's five programmatic tasks (Table 1), each run N times from
//! an empty inventory on fresh generated worlds, with the time to success and the success rate
//! within 2, 5, 10 and 15 minutes, printed in the paper's layout and written as JSON.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use crate::bundled_server::World;
use crate::exec::{ExecRequest, exec};

/// One task: the skill that does it and the item that proves it done.
#[derive(Clone, Copy, Debug)]
pub struct Task {
    pub name: &'static str,
    pub skill: &'static str,
    pub item: &'static str,
}

/// Table 1's tasks, in its order.
pub const TASKS: [Task; 5] = [
    Task { name: "crafting table", skill: "craftCraftingTable", item: "crafting_table" },
    Task { name: "wooden tool", skill: "craftWoodenPickaxe", item: "wooden_pickaxe" },
    Task { name: "stone tool", skill: "craftStonePickaxe", item: "stone_pickaxe" },
    Task { name: "iron tool", skill: "craftIronPickaxe", item: "iron_pickaxe" },
    Task { name: "diamond", skill: "mineDiamond", item: "diamond" },
];

/// The success-rate columns, in minutes.
pub const CHECKPOINTS: [u32; 4] = [2, 5, 10, 15];

#[derive(Clone, Debug)]
pub struct Options {
    pub tasks: Vec<Task>,
    pub runs: usize,
    /// Run `i` of every task plays on the generated world of seed `first_seed + i`.
    pub first_seed: i64,
    /// A run still going after this fails.
    pub limit: Duration,
    pub skills_dirs: Vec<PathBuf>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TaskRun {
    pub task: String,
    pub skill: String,
    pub seed: i64,
    pub success: bool,
    /// From the first prerequisite to the end of the skill.
    pub seconds: f64,
    pub error: Option<String>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TaskSummary {
    pub task: String,
    pub runs: usize,
    pub successes: usize,
    /// Over the successful runs; None without any.
    pub mean_minutes: Option<f64>,
    pub std_minutes: Option<f64>,
    /// Minutes -> the share of runs done within them.
    pub success_within: BTreeMap<u32, f64>,
}

/// What a benchmark run produced, with what it ran on.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Results {
    pub benchmark: String,
    pub commit: String,
    pub server: String,
    /// The planner: the skill library's resolver here, no language model.
    pub model: String,
    pub seeds: Vec<i64>,
    pub limit_minutes: f64,
    pub runs: Vec<TaskRun>,
    pub summary: Vec<TaskSummary>,
}

pub fn task_named(name: &str) -> Option<Task> {
    TASKS.iter().copied().find(|task| task.name.replace(' ', "-") == name || task.skill == name)
}

/// Runs every task `runs` times, one at a time, each on a bundled server of its own.
pub async fn run(options: &Options, mut progress: impl FnMut(&TaskRun)) -> anyhow::Result<Results> {
    let seeds: Vec<i64> = (0..options.runs as i64).map(|i| options.first_seed + i).collect();
    let mut runs = Vec::new();
    for task in &options.tasks {
        for &seed in &seeds {
            let run = run_once(task, seed, options).await?;
            progress(&run);
            runs.push(run);
        }
    }
    let summary = options.tasks.iter().map(|task| summarize(task.name, &runs)).collect();
    Ok(Results {
        benchmark: "programmatic tasks (Odyssey, Table 1)".into(),
        commit: commit(),
        server: format!("bundled test server (flying-squid, Minecraft 26.1), generated world, seeds {}..={}", seeds[0], seeds[seeds.len() - 1]),
        model: "none: the skill graph's resolver".into(),
        seeds,
        limit_minutes: options.limit.as_secs_f64() / 60.0,
        runs,
        summary,
    })
}

async fn run_once(task: &Task, seed: i64, options: &Options) -> anyhow::Result<TaskRun> {
    let request = ExecRequest {
        skill: task.skill.into(),
        args: Vec::new(),
        server: None,
        world: World::Generated { seed },
        username: "benchmark".into(),
        skills_dirs: options.skills_dirs.clone(),
        time_limit: options.limit,
        prerequisites: true,
    };
    let started = Instant::now();
    let report = exec(request).await?;
    let seconds = started.elapsed().as_secs_f64() - report.startup_seconds;
    let made = report.inventory_after.iter().any(|slot| slot.name == task.item);
    let error = match (&report.run.outcome.error, made) {
        (Some(error), _) => Some(error.message.clone()),
        (None, false) => Some(format!("ended without a {}", task.item)),
        (None, true) => None,
    };
    Ok(TaskRun { task: task.name.into(), skill: task.skill.into(), seed, success: error.is_none(), seconds, error })
}

/// Mean and sample standard deviation of the successful runs' minutes, and the success rates.
pub fn summarize(task: &str, runs: &[TaskRun]) -> TaskSummary {
    let mine: Vec<&TaskRun> = runs.iter().filter(|run| run.task == task).collect();
    let minutes: Vec<f64> = mine.iter().filter(|run| run.success).map(|run| run.seconds / 60.0).collect();
    let mean = (!minutes.is_empty()).then(|| minutes.iter().sum::<f64>() / minutes.len() as f64);
    let std = mean.map(|mean| {
        let n = minutes.len();
        if n < 2 { 0.0 } else { (minutes.iter().map(|m| (m - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt() }
    });
    let success_within = CHECKPOINTS
        .iter()
        .map(|&limit| {
            let done = minutes.iter().filter(|&&m| m <= limit as f64).count();
            (limit, if mine.is_empty() { 0.0 } else { done as f64 / mine.len() as f64 })
        })
        .collect();
    TaskSummary { task: task.into(), runs: mine.len(), successes: minutes.len(), mean_minutes: mean, std_minutes: std, success_within }
}

/// Table 1's layout: task, time in minutes (mean ± std), success within 2, 5, 10, 15 minutes.
pub fn markdown(results: &Results) -> String {
    let mut out = String::from("| Task | Time (min) | 2min | 5min | 10min | 15min |\n|---|---|---|---|---|---|\n");
    for row in &results.summary {
        let time = match (row.mean_minutes, row.std_minutes) {
            (Some(mean), Some(std)) => format!("{mean:.2} ± {std:.2}"),
            _ => "-".into(),
        };
        let rates: Vec<String> = CHECKPOINTS.iter().map(|m| format!("{:.1}%", 100.0 * row.success_within[m])).collect();
        out.push_str(&format!("| {} | {time} | {} |\n", row.task, rates.join(" | ")));
    }
    out.push_str(&format!(
        "\n{} run(s) per task, seeds {:?}, limit {} min; {}; {}; commit {}\n",
        results.seeds.len(),
        results.seeds,
        results.limit_minutes,
        results.model,
        results.server,
        results.commit
    ));
    out
}

/// The commit of the source tree the binary was built from, when git can tell.
fn commit() -> String {
    std::process::Command::new("git")
        .args(["-C", env!("CARGO_MANIFEST_DIR"), "rev-parse", "--short", "HEAD"])
        .output()
        .ok()
        .filter(|output| output.status.success())
        .map(|output| String::from_utf8_lossy(&output.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(task: &str, success: bool, minutes: f64) -> TaskRun {
        TaskRun { task: task.into(), skill: String::new(), seed: 0, success, seconds: minutes * 60.0, error: None }
    }

    #[test]
    fn summaries_count_successes_within_each_checkpoint() {
        let runs = [run("diamond", true, 4.0), run("diamond", true, 8.0), run("diamond", false, 15.0), run("iron tool", true, 1.0)];
        let summary = summarize("diamond", &runs);
        assert_eq!((summary.runs, summary.successes), (3, 2));
        assert_eq!(summary.mean_minutes, Some(6.0));
        assert!((summary.std_minutes.unwrap() - 8f64.sqrt()).abs() < 1e-9);
        let rates: Vec<f64> = summary.success_within.values().copied().collect();
        assert_eq!(rates, [0.0, 1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0]);
        assert_eq!(summarize("stone tool", &runs).mean_minutes, None);
    }
}
