//! `odyssey bench merge`: the results files of a suite's shards (`--shard I/K`, played on as
//! many machines by any batch runner) joined into the file one invocation would have written:
//! the runs in the order a sequential suite plays them, the summaries computed again.

use std::path::{Path, PathBuf};

use serde::Serialize;
use serde::de::DeserializeOwned;

use super::timed::TimedTask;
use super::{Provenance, SuiteRun};

/// A suite's results file, as far as merging needs it.
pub trait Mergeable: Serialize + DeserializeOwned + Clone {
    type Run: SuiteRun + Clone;
    fn provenance(&mut self) -> &mut Provenance;
    fn runs(&mut self) -> &mut Vec<Self::Run>;
    /// The tasks in the order the suite plays them.
    fn task_order(&self) -> Vec<String>;
    /// The summaries computed again from the runs.
    fn summarize(&mut self);
}

/// The suites whose results hold their runs and a summary per task that `$summarize` makes.
macro_rules! summarized_suite {
    ($suite:ident, $summarize:expr) => {
        impl Mergeable for super::$suite::Results {
            type Run = super::$suite::TaskRun;
            fn provenance(&mut self) -> &mut Provenance {
                &mut self.provenance
            }
            fn runs(&mut self) -> &mut Vec<Self::Run> {
                &mut self.runs
            }
            fn task_order(&self) -> Vec<String> {
                self.summary.iter().map(|task| task.task.clone()).collect()
            }
            fn summarize(&mut self) {
                for task in &mut self.summary {
                    *task = ($summarize)(&task.task, &self.runs);
                }
            }
        }
    };
}

summarized_suite!(
    programmatic,
    <super::programmatic::Task as TimedTask>::summarize
);
summarized_suite!(farming, <super::farming::Task as TimedTask>::summarize);
summarized_suite!(combat, super::combat::summarize);

impl Mergeable for super::exploration::Results {
    type Run = super::exploration::Run;
    fn provenance(&mut self) -> &mut Provenance {
        &mut self.provenance
    }
    fn runs(&mut self) -> &mut Vec<Self::Run> {
        &mut self.runs
    }
    fn task_order(&self) -> Vec<String> {
        vec![super::exploration::TASK.to_string()]
    }
    fn summarize(&mut self) {}
}

/// Reads the results files at `paths`, all of one suite.
pub fn read<R: Mergeable>(paths: &[PathBuf]) -> anyhow::Result<Vec<(PathBuf, R)>> {
    paths
        .iter()
        .map(|path| {
            let text = std::fs::read_to_string(path)
                .map_err(|err| anyhow::anyhow!("cannot read {}: {err}", path.display()))?;
            let results = serde_json::from_str(&text).map_err(|err| {
                anyhow::anyhow!(
                    "{} is not a results file of this suite: {err}",
                    path.display()
                )
            })?;
            Ok((path.clone(), results))
        })
        .collect()
}

/// The benchmark a results file holds (its `benchmark` field).
pub fn benchmark_of(path: &Path) -> anyhow::Result<String> {
    let text = std::fs::read_to_string(path)
        .map_err(|err| anyhow::anyhow!("cannot read {}: {err}", path.display()))?;
    let value: serde_json::Value = serde_json::from_str(&text)
        .map_err(|err| anyhow::anyhow!("{} is not JSON: {err}", path.display()))?;
    value["benchmark"]
        .as_str()
        .map(str::to_string)
        .ok_or_else(|| anyhow::anyhow!("{} names no benchmark: not a results file", path.display()))
}

/// The shards' results as one: they must come from the same suite with the same options
/// (everything but the runs, the summaries and the commit alike), and hold each run once.
pub fn merge<R: Mergeable>(parts: Vec<(PathBuf, R)>) -> anyhow::Result<R> {
    let mut parts = parts.into_iter();
    let (first_path, mut merged) = parts
        .next()
        .ok_or_else(|| anyhow::anyhow!("no results files to merge"))?;
    let shape = |results: &R| {
        let mut bare = results.clone();
        bare.runs().clear();
        bare.provenance().commit.clear();
        bare.summarize();
        serde_json::to_value(bare).expect("results serialise")
    };
    let expected = shape(&merged);
    let mut commits = vec![merged.provenance().commit.clone()];
    let mut runs: Vec<(PathBuf, R::Run)> = std::mem::take(merged.runs())
        .into_iter()
        .map(|run| (first_path.clone(), run))
        .collect();
    for (path, mut part) in parts {
        anyhow::ensure!(
            shape(&part) == expected,
            "{} is not a shard of the same suite as {}: its tasks, seeds, limits, model, server or skills differ",
            path.display(),
            first_path.display()
        );
        commits.push(part.provenance().commit.clone());
        runs.extend(
            std::mem::take(part.runs())
                .into_iter()
                .map(|run| (path.clone(), run)),
        );
    }
    let tasks = merged.task_order();
    let seeds = merged.provenance().seeds.clone();
    let position = |run: &R::Run| {
        let task = tasks.iter().position(|task| task == run.task());
        let seed = seeds.iter().position(|&seed| seed == run.seed());
        (task.unwrap_or(usize::MAX), seed.unwrap_or(usize::MAX))
    };
    runs.sort_by_key(|(_, run)| position(run));
    for pair in runs.windows(2) {
        let ((first, a), (second, b)) = (&pair[0], &pair[1]);
        anyhow::ensure!(
            position(a) != position(b),
            "{} on seed {} is in both {} and {}: merge each shard once",
            a.task(),
            a.seed(),
            first.display(),
            second.display()
        );
    }
    commits.dedup();
    merged.provenance().commit = commits.join("+");
    *merged.runs() = runs.into_iter().map(|(_, run)| run).collect();
    merged.summarize();
    Ok(merged)
}

#[cfg(test)]
mod tests {
    use super::super::Spread;
    use super::super::programmatic::{Results, Task, TaskRun};
    use super::super::timed::TimedTask;
    use super::*;

    fn run(task: &str, seed: i64, success: bool) -> TaskRun {
        TaskRun {
            task: task.into(),
            goal: format!("obtain a {task}"),
            seed,
            success,
            seconds: 30.0 + seed as f64,
            iterations: 2,
            llm_calls: 0,
            error: (!success).then(|| "timed out".into()),
        }
    }

    fn results(runs: Vec<TaskRun>) -> Results {
        let tasks = ["crafting table", "wooden tool"];
        Results {
            provenance: Provenance {
                benchmark: super::super::programmatic::BENCHMARK.into(),
                commit: "abc1234".into(),
                server: "bundled".into(),
                model: "none: the embedded planner".into(),
                seeds: vec![1, 2, 3],
                skills: vec!["builtin".into()],
                not_emulated: Vec::new(),
            },
            limit_minutes: 15.0,
            summary: tasks
                .iter()
                .map(|task| Task::summarize(task, &runs))
                .collect(),
            runs,
        }
    }

    #[test]
    fn shards_merge_into_the_unsharded_results() {
        let whole = results(vec![
            run("crafting table", 1, true),
            run("crafting table", 2, true),
            run("crafting table", 3, false),
            run("wooden tool", 1, true),
            run("wooden tool", 2, false),
            run("wooden tool", 3, true),
        ]);
        for shards in 1..=4 {
            let parts: Vec<(PathBuf, Results)> = (0..shards)
                .map(|i| {
                    let spread = Spread {
                        parallel: 1,
                        shard: (i, shards),
                    };
                    let runs = whole
                        .runs
                        .iter()
                        .enumerate()
                        .filter(|(position, _)| spread.takes(*position))
                        .map(|(_, run)| run.clone())
                        .collect();
                    (PathBuf::from(format!("shard{i}.json")), results(runs))
                })
                // Given in any order.
                .rev()
                .collect();
            assert_eq!(merge(parts).unwrap(), whole, "{shards} shards");
        }
    }

    #[test]
    fn a_run_in_two_files_or_a_file_of_another_suite_is_refused() {
        let a = results(vec![run("crafting table", 1, true)]);
        let b = results(vec![run("crafting table", 1, false)]);
        let err = merge(vec![("a.json".into(), a.clone()), ("b.json".into(), b)]).unwrap_err();
        assert!(
            err.to_string().contains("is in both a.json and b.json"),
            "{err}"
        );
        let mut other = results(vec![run("crafting table", 2, true)]);
        other.limit_minutes = 5.0;
        let err = merge(vec![("a.json".into(), a), ("c.json".into(), other)]).unwrap_err();
        assert!(
            err.to_string()
                .contains("c.json is not a shard of the same suite"),
            "{err}"
        );
    }
}
