//! `odyssey bench tasks`: the paper's five programmatic tasks (Table 1), each run N times from
//! an empty inventory on fresh worlds through the agent (the embedded planner, or a language
//! model), with the time to success and the success rate within 2, 5, 10 and 15 minutes,
//! printed in the paper's layout and written as JSON.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::play::prompts::Mode;

/// One task: the goal the agent is given and the item that proves it done.
#[derive(Clone, Copy, Debug)]
pub struct Task {
    pub name: &'static str,
    pub goal: &'static str,
    pub item: &'static str,
}

/// Table 1's tasks, in its order.
pub const TASKS: [Task; 5] = [
    Task {
        name: "crafting table",
        goal: "craft a crafting table",
        item: "crafting_table",
    },
    Task {
        name: "wooden tool",
        goal: "craft a wooden pickaxe",
        item: "wooden_pickaxe",
    },
    Task {
        name: "stone tool",
        goal: "craft a stone pickaxe",
        item: "stone_pickaxe",
    },
    Task {
        name: "iron tool",
        goal: "craft an iron pickaxe",
        item: "iron_pickaxe",
    },
    Task {
        name: "diamond",
        goal: "obtain a diamond",
        item: "diamond",
    },
];

/// The success-rate columns, in minutes.
pub const CHECKPOINTS: [u32; 4] = [2, 5, 10, 15];

pub type Options = super::Options<Task>;

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TaskRun {
    pub task: String,
    pub goal: String,
    pub seed: i64,
    pub success: bool,
    /// From the first observation to the end of the run.
    pub seconds: f64,
    pub iterations: usize,
    pub llm_calls: usize,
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
pub type Results = super::timed::Results<TaskRun, TaskSummary>;

pub fn task_named(name: &str) -> Option<Task> {
    TASKS
        .iter()
        .copied()
        .find(|task| task.name.replace(' ', "-") == name)
}

/// The suite's name in its results (`--resume` checks it).
pub const BENCHMARK: &str = "programmatic tasks (Odyssey, Table 1)";

impl super::SuiteRun for TaskRun {
    fn task(&self) -> &str {
        &self.task
    }
    fn seed(&self) -> i64 {
        self.seed
    }
}

impl super::timed::TimedTask for Task {
    type Run = TaskRun;
    type Summary = TaskSummary;
    const BENCHMARK: &'static str = BENCHMARK;
    const NOT_EMULATED: &'static [&'static str] = &[];
    async fn play(self, seed: i64, options: &Options) -> anyhow::Result<TaskRun> {
        // Enough iterations for a plan to be made again after a failure or two; the time limit
        // is what ends a run that does not get there.
        let run_options =
            options
                .setup
                .run_options(Some(self.goal), Mode::LongTerm, seed, 12, options.limit);
        let (summary, _) = options.setup.play(run_options, Vec::new()).await?;
        let made = summary
            .final_inventory
            .get(self.item)
            .is_some_and(|count| *count > 0);
        let error = (!made).then(|| format!("ended without a {}: {}", self.item, summary.ended));
        Ok(TaskRun {
            task: self.name.into(),
            goal: self.goal.into(),
            seed,
            success: made && summary.play_seconds() <= options.limit.as_secs_f64(),
            seconds: summary.play_seconds(),
            iterations: summary.iterations,
            llm_calls: summary.llm_calls,
            error,
        })
    }
    fn name(self) -> &'static str {
        self.name
    }
    /// Mean and sample standard deviation of the successful runs' minutes, and the success rates.
    fn summarize(task: &str, runs: &[TaskRun]) -> TaskSummary {
        let mine: Vec<&TaskRun> = runs.iter().filter(|run| run.task == task).collect();
        let minutes: Vec<f64> = mine
            .iter()
            .filter(|run| run.success)
            .map(|run| run.seconds / 60.0)
            .collect();
        let (mean, std) = super::mean_std(&minutes);
        let success_within = CHECKPOINTS
            .iter()
            .map(|&limit| {
                let done = minutes.iter().filter(|&&m| m <= limit as f64).count();
                (
                    limit,
                    if mine.is_empty() {
                        0.0
                    } else {
                        done as f64 / mine.len() as f64
                    },
                )
            })
            .collect();
        TaskSummary {
            task: task.into(),
            runs: mine.len(),
            successes: minutes.len(),
            mean_minutes: mean,
            std_minutes: std,
            success_within,
        }
    }
}

/// Table 1's layout: task, time in minutes (mean ± std), success within 2, 5, 10, 15 minutes.
pub fn markdown(results: &Results) -> String {
    let rows = results.summary.iter().map(|row| {
        let mut cells = vec![
            row.task.clone(),
            super::format_mean_std(row.mean_minutes, row.std_minutes),
        ];
        cells.extend(
            CHECKPOINTS
                .iter()
                .map(|m| format!("{:.1}%", 100.0 * row.success_within[m])),
        );
        cells
    });
    super::table(
        &["Task", "Time (min)", "2min", "5min", "10min", "15min"],
        rows,
        &[
            format!("limit {} min\n", results.limit_minutes),
            super::footnote(&results.provenance),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::benchmark::timed::TimedTask;

    fn run(task: &str, success: bool, minutes: f64) -> TaskRun {
        TaskRun {
            task: task.into(),
            goal: String::new(),
            seed: 0,
            success,
            seconds: minutes * 60.0,
            iterations: 1,
            llm_calls: 0,
            error: None,
        }
    }

    #[test]
    fn summaries_count_successes_within_each_checkpoint() {
        let runs = [
            run("diamond", true, 4.0),
            run("diamond", true, 8.0),
            run("diamond", false, 15.0),
            run("iron tool", true, 1.0),
        ];
        let summary = Task::summarize("diamond", &runs);
        assert_eq!((summary.runs, summary.successes), (3, 2));
        assert_eq!(summary.mean_minutes, Some(6.0));
        assert!((summary.std_minutes.unwrap() - 8f64.sqrt()).abs() < 1e-9);
        let rates: Vec<f64> = summary.success_within.values().copied().collect();
        assert_eq!(rates, [0.0, 1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0]);
        assert_eq!(Task::summarize("stone tool", &runs).mean_minutes, None);
    }
}
