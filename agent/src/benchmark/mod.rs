//! The paper's capability benchmark, run through the agent (`odyssey run`'s loop) on fresh
//! worlds: the programmatic tasks of Table 1, the dynamic-immediate farming tasks, and
//! autonomous exploration. Each result names the model, the server, the seeds and the commit,
//! and what the server could not emulate.

pub mod combat;
pub mod exploration;
pub mod farming;
pub mod programmatic;

use std::path::PathBuf;
use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::bundled_server::World;
use crate::llm::LlmConfig;
use crate::prompts::Mode;
use crate::run::RunOptions;

/// What a result ran on.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Provenance {
    pub benchmark: String,
    pub commit: String,
    pub server: String,
    /// The language model, or the embedded planner.
    pub model: String,
    pub seeds: Vec<i64>,
    /// The skill folders the agent played with, as given.
    #[serde(default)]
    pub skills: Vec<String>,
    /// Mechanics the tasks involve that the server does not emulate.
    pub not_emulated: Vec<String>,
}

/// Which tasks, how often, within what, where.
#[derive(Clone, Debug)]
pub struct Options<T> {
    pub tasks: Vec<T>,
    pub runs: usize,
    /// Run `i` of every task plays on the generated world of seed `first_seed + i`.
    pub first_seed: i64,
    /// Game time one run may take; a run still going after it fails.
    pub limit: Duration,
    pub setup: Setup,
}

impl<T> Options<T> {
    pub fn seeds(&self) -> Vec<i64> {
        seeds(self.runs, self.first_seed)
    }
}

/// `runs` seeds from `first`.
pub fn seeds(runs: usize, first: i64) -> Vec<i64> {
    (0..runs.max(1) as i64).map(|i| first + i).collect()
}

/// Where and with what the runs play.
#[derive(Clone, Debug)]
pub struct Setup {
    /// `None`: each run gets a bundled test server on the generated world of its seed.
    pub server: Option<String>,
    pub llm: Option<LlmConfig>,
    pub skills_dirs: Vec<PathBuf>,
    pub embedding_model: Option<PathBuf>,
}

impl Setup {
    pub fn provenance(
        &self,
        benchmark: &str,
        seeds: Vec<i64>,
        not_emulated: &[&str],
    ) -> Provenance {
        let server = match &self.server {
            Some(address) => format!("{address} (seeds unused: the server's own world)"),
            None => format!(
                "bundled test server (flying-squid, Minecraft 26.1), generated worlds of seeds {seeds:?}"
            ),
        };
        Provenance {
            benchmark: benchmark.into(),
            commit: commit(),
            server,
            model: self
                .llm
                .as_ref()
                .map(|llm| format!("{} at {}", llm.model, llm.base_url))
                .unwrap_or_else(|| "none: the embedded planner".into()),
            seeds,
            skills: self
                .skills_dirs
                .iter()
                .map(|dir| dir.display().to_string())
                .collect(),
            // A real server emulates everything.
            not_emulated: if self.server.is_none() {
                not_emulated.iter().map(|gap| gap.to_string()).collect()
            } else {
                Vec::new()
            },
        }
    }

    /// One agent run toward `goal` (exploring when `None`) on the world of `seed`, within
    /// `limit` of game time (20 ticks a second).
    pub fn run_options(
        &self,
        goal: Option<&str>,
        mode: Mode,
        seed: i64,
        max_iterations: usize,
        limit: Duration,
    ) -> RunOptions {
        RunOptions {
            goal: goal.map(str::to_string),
            mode: if goal.is_none() { Mode::Explore } else { mode },
            llm: self.llm.clone(),
            top_k: 5,
            max_iterations,
            max_ticks: Some((limit.as_secs_f64() * 20.0) as u64),
            task_limit: limit,
            trace: None,
            reconnect_tries: 3,
            reconnect_backoff: Duration::from_secs(1),
            // A shared server keeps the last run's inventory and surroundings.
            reset_first: self.server.is_some(),
            finale: Vec::new(),
            inspect: None,
            server: self.server.clone(),
            world: World::Generated { seed },
            username: "benchmark".into(),
            auth: protocol::Auth::Offline,
            skills_dirs: self.skills_dirs.clone(),
            embedding_model: self.embedding_model.clone(),
        }
    }
}

/// Where a suite is, for a progress bar or log lines.
pub enum Step<'a, R> {
    /// A run of the task of this name on the world of this seed starts.
    Starting {
        task: &'static str,
        seed: i64,
    },
    Finished(&'a R),
}

/// Runs `one` for every task on every seed, one run at a time, telling `progress` of each as
/// it starts and ends.
pub async fn each_run<T: Copy, R, F>(
    tasks: &[T],
    seeds: &[i64],
    name: impl Fn(T) -> &'static str,
    mut one: impl FnMut(T, i64) -> F,
    mut progress: impl FnMut(Step<'_, R>),
) -> anyhow::Result<Vec<R>>
where
    F: std::future::Future<Output = anyhow::Result<R>>,
{
    let mut runs = Vec::new();
    for &task in tasks {
        for &seed in seeds {
            progress(Step::Starting {
                task: name(task),
                seed,
            });
            let run = one(task, seed).await?;
            progress(Step::Finished(&run));
            runs.push(run);
        }
    }
    Ok(runs)
}

/// The share of `runs` that succeeded, in percent (0 without runs).
pub fn success_rate(successes: usize, runs: usize) -> f64 {
    if runs == 0 {
        0.0
    } else {
        100.0 * successes as f64 / runs as f64
    }
}

/// The mean; `None` for no values.
pub fn mean(values: &[f64]) -> Option<f64> {
    mean_std(values).0
}

/// Mean and sample standard deviation; `None` for no values.
pub fn mean_std(values: &[f64]) -> (Option<f64>, Option<f64>) {
    if values.is_empty() {
        return (None, None);
    }
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    let n = values.len();
    let std = if n < 2 {
        0.0
    } else {
        (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    };
    (Some(mean), Some(std))
}

/// `mean ± std`, or `-`.
pub fn format_mean_std(mean: Option<f64>, std: Option<f64>) -> String {
    match (mean, std) {
        (Some(mean), Some(std)) => format!("{mean:.2} ± {std:.2}"),
        _ => "-".into(),
    }
}

/// The line under each table: what it ran on.
pub fn footnote(provenance: &Provenance) -> String {
    let mut out = format!(
        "\n{} run(s) of each, on seeds {:?}; {}; {}; commit {}\n",
        provenance.seeds.len(),
        provenance.seeds,
        provenance.model,
        provenance.server,
        provenance.commit
    );
    if !provenance.skills.is_empty() {
        out.push_str(&format!("skills: {}\n", provenance.skills.join(", ")));
    }
    for gap in &provenance.not_emulated {
        out.push_str(&format!("not emulated by this server: {gap}\n"));
    }
    out
}

/// The commit of the checkout the binary sits in (`target/debug/odyssey`), when git can tell;
/// `unknown` for a binary copied out of one.
fn commit() -> String {
    let Some(exe_dir) = crate::exe_dir() else {
        return "unknown".into();
    };
    std::process::Command::new("git")
        .arg("-C")
        .arg(exe_dir)
        .args(["rev-parse", "--short", "HEAD"])
        .output()
        .ok()
        .filter(|output| output.status.success())
        .map(|output| String::from_utf8_lossy(&output.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into())
}
