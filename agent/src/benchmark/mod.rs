//! The paper's capability benchmark, run through the agent (`odyssey run`'s loop) on fresh
//! worlds: the programmatic tasks of Table 1, the dynamic-immediate farming tasks, and
//! autonomous exploration. Each result names the model, the server, the seeds and the commit,
//! and what the server could not emulate.

pub mod combat;
pub mod exploration;
pub mod farming;
pub mod hooks;
pub mod many_bots;
pub mod merge;
pub mod numbers;
pub mod programmatic;
pub mod timed;

use std::path::PathBuf;
use std::time::Duration;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::llm::LlmClient;
use crate::play::RunOptions;
use crate::play::prompts::Mode;
use crate::session::bundled_server::World;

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
    /// Run `i` of every task plays on the world of seed `first_seed + i`.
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

/// What the bundled test server leaves out of every world, whatever the suite
/// (`tests/server/README.md`): the runs are easier than vanilla's by these.
const WORLD_NOT_EMULATED: [&str; 2] = [
    "blocks and fluids stand still: sand and gravel dug from under do not fall, water and lava do not flow",
    "no fire, lava or fire damage, drowning or fall damage, and no mobs spawn (only the herds placed with the world and what /summon makes)",
];

/// `runs` seeds from `first`.
pub fn seeds(runs: usize, first: i64) -> Vec<i64> {
    (0..runs.max(1) as i64).map(|i| first + i).collect()
}

/// Where and with what the runs play.
#[derive(Clone, Debug)]
pub struct Setup {
    /// `None`: each run gets a bundled test server on the world of its seed.
    pub server: Option<String>,
    /// The bundled server's world for each run (`vanilla`, the default, or `generated`), from its seed.
    pub world: String,
    pub llm: Option<LlmClient>,
    pub skills_dirs: Vec<PathBuf>,
    pub embedding_model: Option<PathBuf>,
    /// The bots that play at once on one `server`, each under a name of its own.
    pub lanes: Lanes,
    /// The commit the runs play on ([`commit_of_runs`]).
    pub commit: String,
}

/// Runs played at once on one server (`--server` with `--parallel N`): each takes a lane for
/// as long as it plays, a bot name of its own (`benchmark`, `benchmark2`, ...) and a reset
/// that sends it far from the others' (lane k moves 10 000 blocks more along x at each reset).
#[derive(Clone, Debug)]
pub struct Lanes(std::sync::Arc<std::sync::Mutex<Vec<usize>>>);

/// Blocks between two lanes' resets along x; further than any run walks.
const LANE_SPACING: i64 = 10_000;

impl Lanes {
    pub fn new(count: usize) -> Lanes {
        Lanes(std::sync::Arc::new(std::sync::Mutex::new(
            (0..count.max(1)).rev().collect(),
        )))
    }

    /// A free lane, given back when the guard drops; lane 0 when every lane is taken (a
    /// suite plays no more runs at once than it has lanes).
    fn take(&self) -> Lane {
        let lane = self.0.lock().expect("lanes lock").pop().unwrap_or(0);
        Lane {
            lanes: self.clone(),
            lane,
        }
    }
}

struct Lane {
    lanes: Lanes,
    lane: usize,
}

impl Lane {
    fn username(&self) -> String {
        match self.lane {
            0 => "benchmark".into(),
            lane => format!("benchmark{}", lane + 1),
        }
    }
}

impl Drop for Lane {
    fn drop(&mut self) {
        self.lanes.0.lock().expect("lanes lock").push(self.lane);
    }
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
                "bundled test server (flying-squid, Minecraft 26.1), {} worlds of seeds {seeds:?}",
                self.world
            ),
        };
        Provenance {
            benchmark: benchmark.into(),
            commit: self.commit.clone(),
            server,
            model: self
                .llm
                .as_ref()
                .map(LlmClient::describe)
                .unwrap_or_else(|| "none: the embedded planner".into()),
            seeds,
            skills: self
                .skills_dirs
                .iter()
                .map(|dir| dir.display().to_string())
                .collect(),
            // A real server emulates everything.
            not_emulated: if self.server.is_none() {
                not_emulated
                    .iter()
                    .chain(&WORLD_NOT_EMULATED)
                    .map(|gap| gap.to_string())
                    .collect()
            } else {
                Vec::new()
            },
        }
    }

    /// Plays `options` with the hooks the suites read (a reset first on a shared server;
    /// `finale` after the loop, each skill within the run's task limit).
    pub async fn play(
        &self,
        mut options: RunOptions,
        finale: hooks::Finale,
    ) -> Result<(crate::play::Summary, hooks::RunHooks), crate::commands::exec::ExecError> {
        let lane = self.lanes.take();
        options.username = lane.username();
        // A shared server keeps the last run's inventory and surroundings: a reset first,
        // away from where the other lanes play.
        let reset = self.server.as_ref().map(|_| {
            vec![
                serde_json::json!(100 + LANE_SPACING * lane.lane as i64),
                serde_json::json!(100),
            ]
        });
        let mut hooks = hooks::RunHooks::new(reset, finale, options.task_limit);
        let summary = crate::play::run_with(options, &mut hooks).await?;
        Ok((summary, hooks))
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
            overwrite_trace: false,
            reconnect_tries: 3,
            reconnect_backoff: Duration::from_secs(1),
            inspect: None,
            server: self.server.clone(),
            world: World::named(&self.world, seed).unwrap_or(World::Generated { seed }),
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
    /// Recorded by an earlier invocation (`--resume`): not run again.
    Recorded(&'a R),
}

/// A benchmark suite: its tasks and seeds, how one run plays, and how its runs make its
/// results. [`run`] plays any of them the same way.
pub trait Suite {
    type Task: Copy;
    type Run: SuiteRun + Clone;
    type Results;
    fn tasks(&self) -> Vec<Self::Task>;
    fn seeds(&self) -> Vec<i64>;
    fn task_name(task: Self::Task) -> &'static str;
    /// One run of `task` on the world of `seed`.
    fn play(
        &self,
        task: Self::Task,
        seed: i64,
    ) -> impl std::future::Future<Output = anyhow::Result<Self::Run>>;
    /// The results of `runs`, with what they ran on.
    fn results(&self, runs: Vec<Self::Run>) -> Self::Results;
}

/// Plays every task of `suite` on every seed (this shard's share) but for the runs
/// `previous` holds; `save` gets the results so far after each run (see [`each_run`]).
pub async fn run<S: Suite>(
    suite: &S,
    previous: Vec<S::Run>,
    progress: impl FnMut(Step<'_, S::Run>),
    mut save: impl FnMut(&S::Results) -> anyhow::Result<()>,
    spread: Spread,
) -> Finished<S::Results> {
    each_run(
        &suite.tasks(),
        &suite.seeds(),
        S::task_name,
        |task, seed| suite.play(task, seed),
        progress,
        previous,
        |runs| save(&suite.results(runs.to_vec())),
        spread,
    )
    .await
    .map(|runs| suite.results(runs))
}

/// A finished run of a suite: which task on which seed it was, so that `--resume` knows it.
pub trait SuiteRun {
    fn task(&self) -> &str;
    fn seed(&self) -> i64;
}

/// What a suite did: every run that finished, and why it stopped early, if it did (Ctrl-C,
/// or a run that could not be played: its server would not start, its engine died). The runs
/// are the ones to keep either way.
pub struct Finished<T> {
    pub value: T,
    pub stopped: Option<anyhow::Error>,
}

impl<T> Finished<T> {
    pub fn map<U>(self, f: impl FnOnce(T) -> U) -> Finished<U> {
        Finished {
            value: f(self.value),
            stopped: self.stopped,
        }
    }
}

/// How a suite's runs are spread: how many play at once here, and which share of them this
/// invocation plays (`--shard I/K`: every K-th run from the I-th, in the order a sequential
/// suite plays them, so K invocations on K machines together play each run once).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    pub parallel: usize,
    /// `(i, k)`: the i-th of k shards, from 0.
    pub shard: (usize, usize),
}

impl Default for Spread {
    fn default() -> Spread {
        Spread {
            parallel: 1,
            shard: (0, 1),
        }
    }
}

impl Spread {
    /// Whether the run at `position` in the sequential order is this shard's.
    pub fn takes(&self, position: usize) -> bool {
        position % self.shard.1 == self.shard.0
    }

    /// How many of `runs` runs this shard plays.
    pub fn share(&self, runs: usize) -> usize {
        (0..runs).filter(|&position| self.takes(position)).count()
    }
}

/// Runs `one` for every task on every seed (this shard's share of them), `spread.parallel` at
/// a time, but for those `previous` holds already, telling `progress` of each as it starts and
/// ends and handing `save` every run so far after each one ends, in the order a sequential
/// suite plays them (so a suite cut short keeps what it finished, and its file does not depend
/// on which run ended first). The first run that fails to play, or Ctrl-C, stops the suite;
/// the runs still playing then are dropped with their servers.
#[allow(clippy::too_many_arguments)]
pub async fn each_run<T: Copy, R: SuiteRun + Clone, F>(
    tasks: &[T],
    seeds: &[i64],
    name: impl Fn(T) -> &'static str,
    mut one: impl FnMut(T, i64) -> F,
    progress: impl FnMut(Step<'_, R>),
    previous: Vec<R>,
    mut save: impl FnMut(&[R]) -> anyhow::Result<()>,
    spread: Spread,
) -> Finished<Vec<R>>
where
    F: std::future::Future<Output = anyhow::Result<R>>,
{
    use futures_util::StreamExt;
    let progress = std::cell::RefCell::new(progress);
    let order: Vec<(T, &'static str, i64)> = tasks
        .iter()
        .flat_map(|&task| seeds.iter().map(move |&seed| (task, seed)))
        .enumerate()
        .filter(|(position, _)| spread.takes(*position))
        .map(|(_, (task, seed))| (task, name(task), seed))
        .collect();
    let mut done: Vec<Option<R>> = vec![None; order.len()];
    let mut pending = Vec::new();
    for (slot, &(_, task, seed)) in order.iter().enumerate() {
        match previous
            .iter()
            .find(|run| run.task() == task && run.seed() == seed)
        {
            Some(recorded) => {
                progress.borrow_mut()(Step::Recorded(recorded));
                done[slot] = Some(recorded.clone());
            }
            None => pending.push(slot),
        }
    }
    let finished = |done: &[Option<R>]| done.iter().flatten().cloned().collect::<Vec<R>>();
    // One listener for the whole suite: a Ctrl-C that comes between two runs, while nothing
    // awaits it, is kept for the next run rather than lost.
    let mut interrupt =
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::interrupt()) {
            Ok(interrupt) => Some(interrupt),
            Err(err) => {
                tracing::warn!("cannot listen for Ctrl-C ({err}); it will end the suite at once");
                None
            }
        };
    let progress = &progress;
    let mut playing = futures_util::stream::iter(pending)
        .map(|slot| {
            let (task, name, seed) = order[slot];
            let run = one(task, seed);
            async move {
                progress.borrow_mut()(Step::Starting { task: name, seed });
                let played = run
                    .await
                    .map_err(|err| err.context(format!("{name} on seed {seed}")));
                (slot, played)
            }
        })
        .buffer_unordered(spread.parallel.max(1));
    loop {
        let next = tokio::select! {
            next = playing.next() => next,
            Some(()) = async {
                match &mut interrupt {
                    Some(interrupt) => interrupt.recv().await,
                    None => std::future::pending().await,
                }
            } => Some((usize::MAX, Err(crate::commands::exec::ExecError::Interrupted.into()))),
        };
        let Some((slot, played)) = next else {
            break;
        };
        let run = match played {
            Ok(run) => run,
            Err(err) => {
                return Finished {
                    value: finished(&done),
                    stopped: Some(err),
                };
            }
        };
        progress.borrow_mut()(Step::Finished(&run));
        done[slot] = Some(run);
        if let Err(err) = save(&finished(&done)) {
            return Finished {
                value: finished(&done),
                stopped: Some(err),
            };
        }
    }
    Finished {
        value: finished(&done),
        stopped: None,
    }
}

/// Writes `results` to `path` whole or not at all: into a file beside it, then renamed over
/// it, so a crash mid-write leaves the last complete version.
pub fn write_atomically(path: &std::path::Path, results: &impl Serialize) -> anyhow::Result<()> {
    use std::io::Write;
    let dir = path
        .parent()
        .filter(|dir| !dir.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let fail =
        |err: &dyn std::fmt::Display| anyhow::anyhow!("cannot write {}: {err}", path.display());
    let mut file = tempfile::NamedTempFile::new_in(dir).map_err(|err| fail(&err))?;
    serde_json::to_writer_pretty(&mut file, results).map_err(|err| fail(&err))?;
    file.write_all(b"\n").map_err(|err| fail(&err))?;
    file.as_file().sync_all().map_err(|err| fail(&err))?;
    file.persist(path).map_err(|err| fail(&err.error))?;
    Ok(())
}

/// The runs an earlier invocation recorded in `path` (`--resume`), after checking that they
/// are of the same benchmark; none when the file does not exist yet.
pub fn recorded<R: DeserializeOwned>(
    path: &std::path::Path,
    benchmark: &str,
) -> anyhow::Result<Vec<R>> {
    #[derive(Deserialize)]
    struct Recorded<R> {
        benchmark: String,
        runs: Vec<R>,
    }
    let text = match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(err) if err.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(err) => anyhow::bail!("cannot read {} to resume: {err}", path.display()),
    };
    let recorded: Recorded<R> = serde_json::from_str(&text).map_err(|err| {
        anyhow::anyhow!("{} is not a results file to resume ({err})", path.display())
    })?;
    anyhow::ensure!(
        recorded.benchmark == benchmark,
        "{} holds results of {:?}, not of {benchmark:?}: give another --json to resume",
        path.display(),
        recorded.benchmark
    );
    Ok(recorded.runs)
}

/// A Markdown table: the header's cells, then a line per row, then `after` (a note on the
/// limits, the provenance footnote).
pub fn table(
    header: &[&str],
    rows: impl IntoIterator<Item = Vec<String>>,
    after: &[String],
) -> String {
    let line = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
    let mut out = line(
        &header
            .iter()
            .map(|cell| cell.to_string())
            .collect::<Vec<_>>(),
    );
    out.push_str(&format!("|{}\n", "---|".repeat(header.len())));
    for row in rows {
        out.push_str(&line(&row));
    }
    for text in after {
        out.push_str(text);
    }
    out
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

/// The commit the runs of a results file played on: this checkout's, after the one `recorded`
/// (the results file `--resume` goes on with) names when its runs were played on another
/// (`a500869+5d0c00e`, as `bench merge` joins its shards' commits).
pub fn commit_of_runs(recorded: Option<&std::path::Path>) -> String {
    #[derive(Deserialize)]
    struct Recorded {
        commit: String,
    }
    let current = commit();
    let earlier = recorded
        .and_then(|path| std::fs::read_to_string(path).ok())
        .and_then(|text| serde_json::from_str::<Recorded>(&text).ok())
        .map(|recorded| recorded.commit);
    joined_commits(earlier.as_deref(), &current)
}

/// `current` after `earlier`, unless `earlier` already ends with it.
fn joined_commits(earlier: Option<&str>, current: &str) -> String {
    match earlier {
        Some(earlier) if !earlier.is_empty() && earlier.rsplit('+').next() != Some(current) => {
            format!("{earlier}+{current}")
        }
        Some(earlier) if !earlier.is_empty() => earlier.to_string(),
        _ => current.to_string(),
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn setup(server: Option<&str>) -> Setup {
        Setup {
            server: server.map(str::to_string),
            world: "vanilla".into(),
            llm: None,
            skills_dirs: vec![],
            embedding_model: None,
            lanes: Lanes::new(1),
            commit: "abc1234".into(),
        }
    }

    #[test]
    fn a_resumed_file_names_the_commits_its_runs_played_on() {
        assert_eq!(joined_commits(None, "b"), "b");
        assert_eq!(joined_commits(Some("a"), "b"), "a+b");
        assert_eq!(joined_commits(Some("a+b"), "b"), "a+b");
        assert_eq!(joined_commits(Some("b"), "b"), "b");
        assert_eq!(joined_commits(Some(""), "b"), "b");
    }

    #[test]
    fn results_on_the_test_server_name_what_its_worlds_leave_out_and_a_real_server_nothing() {
        let bundled = setup(None).provenance("b", vec![1], &["a gap of the suite's"]);
        assert_eq!(bundled.not_emulated[0], "a gap of the suite's");
        assert!(bundled.not_emulated[1].contains("sand and gravel"));
        assert!(bundled.not_emulated[2].contains("fall damage"));
        assert!(bundled.server.contains("vanilla worlds of seeds [1]"));
        let real = setup(Some("mc.example.org:25565")).provenance("b", vec![1], &["a gap"]);
        assert!(real.not_emulated.is_empty());
    }

    #[test]
    fn lanes_give_each_run_at_once_a_name_of_its_own_and_take_them_back() {
        let lanes = Lanes::new(2);
        let (first, second) = (lanes.take(), lanes.take());
        assert_eq!(
            (first.username(), second.username()),
            ("benchmark".into(), "benchmark2".into())
        );
        drop(first);
        assert_eq!(lanes.take().username(), "benchmark");
    }
}
