//! Suites of tasks timed against one limit and played by [`Options`] alone (`bench tasks`,
//! `bench farming`): the shape of their results, and the one [`Suite`] they share. A suite
//! of this kind is its task type: how one run plays and how a task's runs sum up.

use std::future::Future;

use serde::{Deserialize, Serialize};

use super::{Options, Provenance, Suite, SuiteRun};

/// What such a suite produced: its runs and a summary per task, with what they ran on.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Results<R, S> {
    #[serde(flatten)]
    pub provenance: Provenance,
    pub limit_minutes: f64,
    pub runs: Vec<R>,
    pub summary: Vec<S>,
}

/// A task of such a suite.
pub trait TimedTask: Copy {
    type Run: SuiteRun + Clone;
    type Summary;
    /// The suite's name in its results (`--resume` and `bench merge` check it).
    const BENCHMARK: &'static str;
    /// What the test server leaves out of these tasks' worlds, beside every world's gaps.
    const NOT_EMULATED: &'static [&'static str];
    fn name(self) -> &'static str;
    /// One run of the task on the world of `seed`.
    fn play(
        self,
        seed: i64,
        options: &Options<Self>,
    ) -> impl Future<Output = anyhow::Result<Self::Run>>;
    /// The summary of the runs of the task named `task` among `runs`.
    fn summarize(task: &str, runs: &[Self::Run]) -> Self::Summary;
}

impl<T: TimedTask> Suite for Options<T> {
    type Task = T;
    type Run = T::Run;
    type Results = Results<T::Run, T::Summary>;
    fn tasks(&self) -> Vec<T> {
        self.tasks.clone()
    }
    fn seeds(&self) -> Vec<i64> {
        Options::seeds(self)
    }
    fn task_name(task: T) -> &'static str {
        task.name()
    }
    fn play(&self, task: T, seed: i64) -> impl Future<Output = anyhow::Result<T::Run>> {
        task.play(seed, self)
    }
    fn results(&self, runs: Vec<T::Run>) -> Self::Results {
        let summary = self
            .tasks
            .iter()
            .map(|task| T::summarize(task.name(), &runs))
            .collect();
        Results {
            provenance: self
                .setup
                .provenance(T::BENCHMARK, self.seeds(), T::NOT_EMULATED),
            limit_minutes: self.limit.as_secs_f64() / 60.0,
            runs,
            summary,
        }
    }
}
