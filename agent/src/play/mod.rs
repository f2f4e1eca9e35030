//! `odyssey run`: the agent's loop. Each iteration observes, asks the planner for a task, the
//! actor for a skill, runs it through the resolver, observes again and asks the critic,
//! within an iteration and a game-tick budget (`game.rs`, a step each). A lost connection is
//! regained with backoff (`connection.rs`), and the run goes on; every step is written to the
//! trace (`trace.rs`, with its lines' schema).

pub mod actor;
mod connection;
pub mod critic;
mod game;
pub mod graph_planner;
pub mod observation;
pub mod planner;
pub mod prompts;
pub mod trace;

use std::path::PathBuf;
use std::time::Duration;

use engine::Engine;
use protocol::Bot;
use serde::Serialize;

use crate::commands::exec::ExecError;
use crate::inspector::InspectOptions;
use crate::llm::LlmClient;
use crate::play::game::Game;
use crate::play::observation::Observation;
use crate::play::prompts::Mode;
use crate::play::trace::{Line, Trace};
use crate::session::bundled_server::World;

#[derive(Clone, Debug)]
pub struct RunOptions {
    /// `None` explores.
    pub goal: Option<String>,
    pub mode: Mode,
    /// `None` runs the embedded planner, with no language model.
    pub llm: Option<LlmClient>,
    pub top_k: usize,
    pub max_iterations: usize,
    /// Game ticks the run may take (20 a second), when limited.
    pub max_ticks: Option<u64>,
    /// Seconds one task may run, prerequisites included.
    pub task_limit: Duration,
    pub trace: Option<PathBuf>,
    /// Replace an existing trace file rather than append to it.
    pub overwrite_trace: bool,
    pub reconnect_tries: u32,
    /// Waited before the first reconnection attempt, doubled before each next one.
    pub reconnect_backoff: Duration,
    pub server: Option<String>,
    pub world: World,
    pub username: String,
    pub auth: protocol::Auth,
    pub skills_dirs: Vec<PathBuf>,
    pub embedding_model: Option<PathBuf>,
    pub inspect: Option<InspectOptions>,
}

/// What the run did, printed at its end and written last to the trace.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub goal: Option<String>,
    pub mode: Mode,
    pub model: String,
    pub retriever: String,
    pub server: String,
    pub goal_met: bool,
    /// Why the run ended.
    pub ended: String,
    pub iterations: usize,
    pub completed: Vec<String>,
    pub failed: Vec<String>,
    pub reconnects: u32,
    /// Questions asked of the language model (each re-ask counts).
    pub llm_calls: usize,
    pub seconds: f64,
    /// Of `seconds`, those before the first iteration (server start, connection, reset).
    pub startup_seconds: f64,
    pub ticks: u64,
    pub final_inventory: std::collections::BTreeMap<String, u32>,
    pub final_health: f32,
    /// Times the bot died (and respawned) during the run.
    pub deaths: u32,
}

impl Summary {
    /// Seconds from the first iteration to the end: the time the benchmarks measure.
    pub fn play_seconds(&self) -> f64 {
        self.seconds - self.startup_seconds
    }
}

/// What a caller that needs more than the summary (the benchmarks) does at the loop's edges
/// and sees of each iteration; every step has a default that does nothing (`odyssey run`'s).
pub(crate) trait Hooks {
    /// Once the engine is up, before the first iteration (a reset of a shared server).
    async fn before_first(&mut self, _engine: &Engine) -> Result<(), ExecError> {
        Ok(())
    }

    /// After each iteration whose skill ran.
    fn after_iteration(&mut self, _iteration: &Iteration<'_>) {}

    /// Once the loop has ended, whatever its outcome, the bot still in the world (a test of
    /// what the run prepared: an arena, monsters, the fight).
    async fn after_last(&mut self, _engine: &Engine) -> Result<(), ExecError> {
        Ok(())
    }

    /// The bot as it was last observed, before it disconnects (`None` when it could not be).
    fn ended(&mut self, _last: Option<&Observation>) {}
}

/// No hooks: the loop as `odyssey run` plays it.
pub(crate) struct NoHooks;

impl Hooks for NoHooks {}

/// One iteration whose skill ran, as hooks see it.
pub(crate) struct Iteration<'a> {
    pub number: usize,
    /// The bot after the skill.
    pub after: &'a Observation,
    pub outcome: &'a engine::RunOutcome,
    pub bot: &'a Bot,
    /// Blocks travelled since the run started.
    pub travelled: f64,
    /// Seconds since the run started.
    pub seconds: f64,
}

/// Plays as [`RunOptions`] say and returns the summary. The trace, when one was asked for,
/// ends with an `end` line whatever ends the run: the summary, the error that ended it, or
/// Ctrl-C (which then ends the run with [`ExecError::Interrupted`]).
pub async fn run(options: RunOptions) -> Result<Summary, ExecError> {
    run_with(options, &mut NoHooks).await
}

/// [`run`], with `hooks` called at the loop's edges and after each iteration.
pub(crate) async fn run_with(
    options: RunOptions,
    hooks: &mut impl Hooks,
) -> Result<Summary, ExecError> {
    let mut trace =
        Trace::open(options.trace.as_deref(), options.overwrite_trace).map_err(ExecError::Trace)?;
    let played = tokio::select! {
        played = play(options, &mut trace, hooks) => played,
        _ = tokio::signal::ctrl_c() => Err(ExecError::Interrupted),
    };
    match &played {
        Ok(summary) => trace.end(&Line::End(summary)),
        Err(err) => trace.end(&Line::Aborted {
            ended: format!("error: {err}"),
        }),
    }
    played
}

/// Sets the game up, plays its iterations and sums it up.
async fn play(
    options: RunOptions,
    trace: &mut Trace,
    hooks: &mut impl Hooks,
) -> Result<Summary, ExecError> {
    let mut game = Game::set_up(options, trace, hooks).await?;
    let ended = game.play().await?;
    game.finish(ended).await
}
