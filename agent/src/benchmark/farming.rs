//! `odyssey bench farming`: the paper's dynamic-immediate planning tasks (collect seeds, hoe
//! farmland, shear a sheep, milk a cow, cook meat, obtain leather, make sugar, collect water),
//! each from an empty inventory on fresh worlds through the agent, the planner choosing the
//! next task from the state each time: success, time and language-model calls per task.

use serde::{Deserialize, Serialize};

use crate::play::prompts::Mode;

/// What proves a task done at the end of its run.
#[derive(Clone, Copy, Debug)]
pub enum Proof {
    /// Any of these items in the inventory.
    Holds(&'static [&'static str]),
    /// This block among the nearby blocks, and the agent judged the goal met.
    Near(&'static str),
}

#[derive(Clone, Copy, Debug)]
pub struct Task {
    pub name: &'static str,
    pub goal: &'static str,
    pub proof: Proof,
}

pub const TASKS: [Task; 8] = [
    Task {
        name: "collect seeds",
        goal: "collect wheat seeds",
        proof: Proof::Holds(&["wheat_seeds"]),
    },
    Task {
        name: "hoe farmland",
        goal: "hoe farmland",
        proof: Proof::Near("farmland"),
    },
    Task {
        name: "shear sheep",
        goal: "shear a sheep",
        proof: Proof::Holds(&["white_wool"]),
    },
    Task {
        name: "milk cow",
        goal: "milk a cow",
        proof: Proof::Holds(&["milk_bucket"]),
    },
    Task {
        name: "cook meat",
        goal: "cook meat",
        proof: Proof::Holds(&[
            "cooked_beef",
            "cooked_mutton",
            "cooked_porkchop",
            "cooked_chicken",
        ]),
    },
    Task {
        name: "obtain leather",
        goal: "obtain leather",
        proof: Proof::Holds(&["leather"]),
    },
    Task {
        name: "make sugar",
        goal: "make sugar",
        proof: Proof::Holds(&["sugar"]),
    },
    Task {
        name: "collect water",
        goal: "collect water",
        proof: Proof::Holds(&["water_bucket"]),
    },
];

/// What the test server leaves out of these tasks' world.
const NOT_EMULATED: [&str; 2] = [
    "animals neither wander nor follow food, and do not flee when hit",
    "crops do not grow and farmland does not dry out (the tasks need neither)",
];

pub fn task_named(name: &str) -> Option<Task> {
    TASKS
        .iter()
        .copied()
        .find(|task| task.name.replace(' ', "-") == name)
}

pub type Options = super::Options<Task>;

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TaskRun {
    pub task: String,
    pub seed: i64,
    pub success: bool,
    pub seconds: f64,
    pub iterations: usize,
    pub llm_calls: usize,
    pub ended: String,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TaskSummary {
    pub task: String,
    pub runs: usize,
    pub successes: usize,
    /// Over the successful runs.
    pub mean_minutes: Option<f64>,
    pub std_minutes: Option<f64>,
    pub mean_llm_calls: f64,
}

pub type Results = super::timed::Results<TaskRun, TaskSummary>;

/// The suite's name in its results (`--resume` checks it).
pub const BENCHMARK: &str = "dynamic-immediate planning: farming tasks (Odyssey)";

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
    const NOT_EMULATED: &'static [&'static str] = &NOT_EMULATED;
    async fn play(self, seed: i64, options: &Options) -> anyhow::Result<TaskRun> {
        let run_options =
            options
                .setup
                .run_options(Some(self.goal), Mode::Dynamic, seed, 24, options.limit);
        let (summary, hooks) = options.setup.play(run_options, Vec::new()).await?;
        let proven = match self.proof {
            Proof::Holds(items) => items.iter().any(|item| {
                summary
                    .final_inventory
                    .get(*item)
                    .is_some_and(|count| *count > 0)
            }),
            Proof::Near(block) => summary.goal_met && hooks.final_nearby_blocks.contains(block),
        };
        let seconds = summary.play_seconds();
        Ok(TaskRun {
            task: self.name.into(),
            seed,
            success: proven && seconds <= options.limit.as_secs_f64(),
            seconds,
            iterations: summary.iterations,
            llm_calls: summary.llm_calls,
            ended: summary.ended,
        })
    }
    fn name(self) -> &'static str {
        self.name
    }
    fn summarize(task: &str, runs: &[TaskRun]) -> TaskSummary {
        let mine: Vec<&TaskRun> = runs.iter().filter(|run| run.task == task).collect();
        let minutes: Vec<f64> = mine
            .iter()
            .filter(|run| run.success)
            .map(|run| run.seconds / 60.0)
            .collect();
        let (mean_minutes, std_minutes) = super::mean_std(&minutes);
        let calls: Vec<f64> = mine.iter().map(|run| run.llm_calls as f64).collect();
        TaskSummary {
            task: task.into(),
            runs: mine.len(),
            successes: minutes.len(),
            mean_minutes,
            std_minutes,
            mean_llm_calls: super::mean(&calls).unwrap_or(0.0),
        }
    }
}

/// Task, success rate, time of the successes, language-model calls.
pub fn markdown(results: &Results) -> String {
    let rows = results.summary.iter().map(|row| {
        vec![
            row.task.clone(),
            format!("{:.1}%", super::success_rate(row.successes, row.runs)),
            super::format_mean_std(row.mean_minutes, row.std_minutes),
            format!("{:.1}", row.mean_llm_calls),
        ]
    });
    super::table(
        &["Task", "Success", "Time (min)", "LLM calls"],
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

    #[test]
    fn every_goal_is_planned_to_a_skill_of_the_library() {
        let (library, _) =
            graph::Library::load(&[std::path::PathBuf::from(graph::builtin::DIR)]).unwrap();
        let graph = graph::SkillGraph::build(library).0;
        let retriever = crate::retrieval::Retriever::bm25_only(&graph);
        let mut empty = crate::play::observation::Observation::for_tests(&["grass_block"]);
        empty.inventory.clear();
        for task in TASKS {
            let mut planner =
                crate::play::planner::Planner::new(Mode::Dynamic, Some(task.goal.into()));
            let past = crate::play::prompts::History {
                completed: &[],
                failed: &[],
                critique: None,
            };
            let rt = tokio::runtime::Builder::new_current_thread()
                .build()
                .unwrap();
            let decision =
                rt.block_on(planner.next(None, &graph, &retriever, &empty, &past, &mut Vec::new()));
            let crate::play::planner::Decision::Do(planned) = decision else {
                panic!("{}: {decision:?}", task.name)
            };
            assert!(
                graph.skill(planned.skill.as_deref().unwrap()).is_some(),
                "{}",
                task.name
            );
        }
    }
}
