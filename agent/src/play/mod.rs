//! `odyssey run`: the agent's loop. Each iteration observes, asks the planner for a task, the
//! actor for a skill, runs it through the resolver, observes again and asks the critic,
//! within an iteration and a game-tick budget. A lost connection is regained with backoff,
//! and the run goes on; every step is written to the trace.

pub mod actor;
pub mod critic;
pub mod graph_planner;
pub mod observation;
pub mod planner;
pub mod prompts;
pub mod trace;

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use engine::{Engine, SkillLibrary};
use protocol::{Bot, ConnectOptions};
use serde::Serialize;

use crate::commands::exec::ExecError;
use crate::inspector::{AgentEvent, InspectOptions, InspectedMode, Inspector};
use crate::llm::LlmClient;
use crate::play::observation::{InventoryDiff, Observation, Observer};
use crate::play::planner::{Decision, Planner, Task};
use crate::play::prompts::{CriticInput, History, Mode};
use crate::play::trace::{Exchange, Trace};
use crate::retrieval::Retriever;
use crate::session::bundled_server::World;

/// Iterations in a row without a task before the run ends.
const IDLE_ITERATIONS: usize = 3;
/// The longest wait between reconnection attempts.
const MAX_BACKOFF: Duration = Duration::from_secs(30);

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

#[derive(Serialize)]
#[serde(tag = "event", rename_all = "snake_case")]
enum Line<'a> {
    Start {
        goal: Option<&'a str>,
        mode: Mode,
        model: &'a str,
        retriever: &'a str,
        retriever_note: Option<&'a str>,
        server: &'a str,
    },
    Iteration(Box<IterationRecord>),
    Disconnected {
        iteration: usize,
        reason: String,
    },
    Reconnected {
        iteration: usize,
        tries: u32,
        seconds: f64,
    },
    End(&'a Summary),
    /// The end of a run that ended without a summary.
    #[serde(rename = "end")]
    Aborted {
        ended: String,
    },
}

#[derive(Serialize)]
struct IterationRecord {
    iteration: usize,
    observation: Observation,
    exchanges: Vec<Exchange>,
    task: Option<Task>,
    /// Why nothing ran, when nothing did.
    skipped: Option<String>,
    choice: Option<crate::play::actor::Choice>,
    run: Option<engine::ResolvedRun>,
    inventory_diff: Option<InventoryDiff>,
    verdict: Option<crate::play::critic::Verdict>,
    timings: Timings,
    ticks: u64,
}

#[derive(Default, Serialize)]
struct Timings {
    plan: f64,
    act: f64,
    run: f64,
    critique: f64,
}

/// The tasks done and failed so far, and what went wrong with the last one.
#[derive(Default)]
struct Tasks {
    completed: Vec<String>,
    failed: Vec<String>,
    critique: Option<String>,
}

impl Tasks {
    fn history(&self) -> History<'_> {
        History {
            completed: &self.completed,
            failed: &self.failed,
            critique: self.critique.as_deref(),
        }
    }

    fn done(&mut self, task: &Task) {
        self.completed.push(task.text.clone());
        self.critique = None;
    }

    /// Also tells the planner, which plans a long-term goal again.
    fn failed(&mut self, task: &Task, why: String, planner: &mut Planner) {
        self.failed.push(task.text.clone());
        self.critique = Some(why);
        planner.failed();
    }
}

/// The bot and the engine driving it; made again after a lost connection.
struct Session {
    bot: Arc<Bot>,
    engine: Arc<Engine>,
}

/// Who watches each session: the observer, and the live inspector when there is one.
struct Watchers {
    observer: Observer,
    inspector: Option<Inspector>,
}

impl Watchers {
    fn publish(&self, event: &AgentEvent) {
        if let Some(inspector) = &self.inspector {
            inspector.publish(event);
        }
    }
}

impl Session {
    /// The engine on `bot`, with the observer and the inspector watching it.
    fn new(
        bot: Arc<Bot>,
        library: SkillLibrary,
        watchers: &Watchers,
    ) -> Result<Session, ExecError> {
        let engine = Arc::new(Engine::start(bot.clone(), library)?);
        watchers.observer.attach(&bot);
        if let Some(inspector) = &watchers.inspector {
            inspector.attach(engine.clone(), bot.clone());
        }
        Ok(Session { bot, engine })
    }

    async fn open(
        address: &str,
        options: &RunOptions,
        library: SkillLibrary,
        watchers: &Watchers,
    ) -> Result<Session, ExecError> {
        let connect = ConnectOptions {
            auth: options.auth.clone(),
            ..ConnectOptions::new(address, &options.username)
        };
        Session::new(Arc::new(Bot::connect(connect).await?), library, watchers)
    }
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

async fn play(
    options: RunOptions,
    trace: &mut Trace,
    hooks: &mut impl Hooks,
) -> Result<Summary, ExecError> {
    let started = Instant::now();
    let library = crate::session::library::load(&options.skills_dirs)?;
    let graph = library.graph.clone();
    let (retriever, retriever_note) = match options.llm {
        Some(_) => Retriever::new(&graph, options.embedding_model.as_deref()),
        None => (Retriever::bm25_only(&graph), None),
    };
    // Once per process: a benchmark starts a run per task and seed.
    static SAID: std::sync::Once = std::sync::Once::new();
    if let Some(note) = &retriever_note {
        SAID.call_once(|| tracing::warn!("{note}"));
    }
    let llm = options.llm.clone();
    let model = llm
        .as_ref()
        .map(|llm| llm.model().to_string())
        .unwrap_or_else(|| "none: the embedded planner".into());
    let (_bundled, address, bot) = crate::session::connect(
        options.server.as_deref(),
        options.world,
        &options.username,
        &options.auth,
    )
    .await?;
    let inspector = match &options.inspect {
        Some(inspect) => {
            Some(Inspector::start(inspect, InspectedMode::Run, &options.username, &address).await?)
        }
        None => None,
    };
    let watchers = Watchers {
        observer: Observer::default(),
        inspector,
    };
    let observer = &watchers.observer;
    let mut session = Session::new(bot, library, &watchers)?;
    trace.write(&Line::Start {
        goal: options.goal.as_deref(),
        mode: options.mode,
        model: &model,
        retriever: retriever.name(),
        retriever_note: retriever_note.as_deref(),
        server: &address,
    });

    hooks.before_first(&session.engine).await?;
    let startup_seconds = started.elapsed().as_secs_f64();
    let mut planner = Planner::new(options.mode, options.goal.clone());
    let actor = crate::play::actor::Actor {
        llm: llm.as_ref(),
        graph: &graph,
        retriever: &retriever,
        top_k: options.top_k,
    };
    let mut tasks = Tasks::default();
    let mut last_skill: Option<String> = None;
    let (mut ticks, mut reconnects, mut idle, mut goal_met, mut llm_calls) =
        (0u64, 0u32, 0usize, false, 0usize);
    // Deaths on connections since lost; the live one counts its own.
    let mut earlier_deaths = 0u32;
    let mut iteration = 0;
    let bar = crate::cli::progress::Progress::new(options.max_iterations, "iterations");
    let ended = loop {
        if iteration >= options.max_iterations {
            break format!(
                "the budget of {} iterations is spent",
                options.max_iterations
            );
        }
        if let Some(limit) = options.max_ticks.filter(|limit| ticks >= *limit) {
            break format!("the budget of {limit} game ticks is spent");
        }
        iteration += 1;
        let lost = Lost {
            trace: &mut *trace,
            reconnects: &mut reconnects,
            deaths: &mut earlier_deaths,
        };
        let before = match observe_or_reconnect(
            &mut session,
            &watchers,
            &address,
            &options,
            iteration,
            lost,
        )
        .await
        {
            Ok(observation) => observation,
            Err(reason) => break reason,
        };
        watchers.publish(&AgentEvent::Observation {
            iteration,
            observation: &before,
        });
        watchers.publish(&AgentEvent::Inventory {
            items: before.inventory.clone(),
        });
        let mut record = IterationRecord {
            iteration,
            observation: before.clone(),
            exchanges: Vec::new(),
            task: None,
            skipped: None,
            choice: None,
            run: None,
            inventory_diff: None,
            verdict: None,
            timings: Timings::default(),
            ticks: 0,
        };
        let past = tasks.history();
        let clock = Instant::now();
        let decision = planner
            .next(
                llm.as_ref(),
                &graph,
                &retriever,
                &before,
                &past,
                &mut record.exchanges,
            )
            .await;
        record.timings.plan = clock.elapsed().as_secs_f64();
        let task = match decision {
            Decision::Do(task) => task,
            Decision::GoalMet { reason } => {
                goal_met = true;
                iteration -= 1;
                break reason;
            }
            Decision::Stop { reason } => {
                record.skipped = Some(reason.clone());
                emit(&mut *trace, &mut llm_calls, record);
                break reason;
            }
            Decision::Skip { reason } => {
                idle += 1;
                record.skipped = Some(reason.clone());
                crate::cli::progress::say(&format!("iteration {iteration}: {reason}"));
                emit(&mut *trace, &mut llm_calls, record);
                if idle >= IDLE_ITERATIONS {
                    break format!(
                        "no task for {IDLE_ITERATIONS} iterations in a row; the last time: {reason}"
                    );
                }
                continue;
            }
        };
        idle = 0;
        watchers.publish(&AgentEvent::Task {
            iteration,
            task: &task.text,
            skill: task.skill.as_deref(),
        });
        record.task = Some(task.clone());
        let clock = Instant::now();
        let choice = actor
            .choose(
                &task,
                last_skill.as_deref(),
                tasks.critique.as_deref(),
                &mut record.exchanges,
            )
            .await;
        record.timings.act = clock.elapsed().as_secs_f64();
        let choice = match choice {
            Ok(choice) => choice,
            Err(reason) => {
                crate::cli::progress::say(&format!(
                    "iteration {iteration}: {}: {reason}",
                    task.text
                ));
                tasks.failed(&task, reason.clone(), &mut planner);
                record.skipped = Some(reason);
                emit(&mut *trace, &mut llm_calls, record);
                continue;
            }
        };
        watchers.publish(&AgentEvent::Choice {
            iteration,
            skill: &choice.skill,
            args: &choice.args,
            chosen_by: choice.chosen_by,
            candidates: &choice.candidates,
        });
        let limit = task_limit(&options, ticks);
        let clock = Instant::now();
        let outcome = session
            .engine
            .run_resolved(&choice.skill, choice.args.clone(), limit)
            .await?;
        record.timings.run = clock.elapsed().as_secs_f64();
        let after = match observer.observe(&session.bot) {
            Ok(after) => after,
            // The server went away during the skill: the next iteration reconnects.
            Err(err) => {
                let reason = format!("{}: {err}", choice.skill);
                crate::cli::progress::say(&format!("iteration {iteration}: {reason}"));
                tasks.failed(&task, reason, &mut planner);
                record.choice = Some(choice);
                record.run = Some(outcome);
                emit(&mut *trace, &mut llm_calls, record);
                continue;
            }
        };
        record.ticks = match (before.status.world_age, after.status.world_age) {
            (Some(was), Some(is)) if is >= was => is - was,
            _ => (record.timings.run * 20.0) as u64,
        };
        ticks += record.ticks;
        let diff = InventoryDiff::between(&before.inventory, &after.inventory);
        let clock = Instant::now();
        let ran = Ran {
            task: &task,
            skill: &choice.skill,
            outcome: &outcome.outcome,
            before: &before,
            after: &after,
            diff: &diff,
        };
        let verdict = critique(llm.as_ref(), &graph, &ran, &mut record.exchanges).await;
        record.timings.critique = clock.elapsed().as_secs_f64();
        watchers.publish(&AgentEvent::Verdict {
            iteration,
            task: &task.text,
            success: verdict.success,
            critique: &verdict.critique,
        });
        // A failure says why on its line: the critique, cut to a line's length.
        let done = match verdict.success {
            true => "done".to_string(),
            false => format!("failed: {}", first_chars(&verdict.critique, 160)),
        };
        bar.finished(&format!(
            "iteration {iteration}: {} -> {} {done} ({:.1} s) {}",
            task.text,
            choice.skill,
            record.timings.run,
            diff.describe()
        ));
        if verdict.success {
            tasks.done(&task);
        } else {
            tasks.failed(&task, verdict.critique.clone(), &mut planner);
        }
        last_skill = Some(choice.skill.clone());
        hooks.after_iteration(&Iteration {
            number: iteration,
            after: &after,
            outcome: &outcome.outcome,
            bot: &session.bot,
            travelled: observer.travelled(),
            seconds: started.elapsed().as_secs_f64(),
        });
        let done = if verdict.success {
            planner.done(&task)
        } else {
            None
        };
        record.choice = Some(choice);
        record.run = Some(outcome);
        record.inventory_diff = Some(diff);
        record.verdict = Some(verdict);
        emit(&mut *trace, &mut llm_calls, record);
        if let Some(reason) = done {
            goal_met = true;
            break reason;
        }
    };
    hooks.after_last(&session.engine).await?;
    let last = observer.observe(&session.bot).ok();
    hooks.ended(last.as_ref());
    let (final_inventory, final_health) = match last {
        Some(last) => (last.inventory, last.status.health),
        None => Default::default(),
    };
    let goal_met = goal_met
        || planner.target().is_some_and(|target| {
            final_inventory
                .get(&target.item)
                .is_some_and(|count| *count >= target.count)
        });
    session.bot.disconnect();
    let summary = Summary {
        goal: options.goal.clone(),
        mode: options.mode,
        model,
        retriever: retriever.name().into(),
        server: address,
        goal_met,
        ended,
        iterations: iteration,
        completed: tasks.completed,
        failed: tasks.failed,
        reconnects,
        llm_calls,
        seconds: started.elapsed().as_secs_f64(),
        startup_seconds,
        ticks,
        final_inventory,
        final_health,
        deaths: earlier_deaths + session.bot.deaths(),
    };
    watchers.publish(&AgentEvent::RunEnded {
        goal_met: summary.goal_met,
        ended: &summary.ended,
        iterations: summary.iterations,
        completed: &summary.completed,
        failed: &summary.failed,
    });
    Ok(summary)
}

/// How long the next task may run: its own limit, or what is left of the run's budget of
/// ticks when that is less.
fn task_limit(options: &RunOptions, ticks: u64) -> Duration {
    match options.max_ticks {
        Some(limit) => options
            .task_limit
            .min(Duration::from_millis(limit.saturating_sub(ticks) * 50)),
        None => options.task_limit,
    }
}

/// A task's skill as it ran, and the bot before and after it: what the critic judges.
struct Ran<'a> {
    task: &'a Task,
    skill: &'a str,
    outcome: &'a engine::RunOutcome,
    before: &'a Observation,
    after: &'a Observation,
    diff: &'a InventoryDiff,
}

/// The critic's verdict on what ran: the model's, or the embedded critic's without one.
async fn critique(
    llm: Option<&LlmClient>,
    graph: &graph::SkillGraph,
    ran: &Ran<'_>,
    exchanges: &mut Vec<Exchange>,
) -> crate::play::critic::Verdict {
    let report = match &ran.outcome.error {
        Some(error) => format!("failed: {}", error.message),
        None => format!(
            "returned {}; said: {}",
            ran.outcome.result,
            ran.outcome.chat.join(" | ")
        ),
    };
    let input = CriticInput {
        task: &ran.task.text,
        skill: ran.skill,
        report: &report,
        before: ran.before,
        after: ran.after,
        diff: ran.diff,
    };
    let error = ran
        .outcome
        .error
        .as_ref()
        .map(|error| error.message.as_str());
    crate::play::critic::judge(llm, graph, &input, ran.outcome.success, error, exchanges).await
}

/// Writes an iteration to the trace, counting the questions it asked the model.
fn emit(trace: &mut Trace, llm_calls: &mut usize, record: IterationRecord) {
    *llm_calls += record
        .exchanges
        .iter()
        .map(|exchange| exchange.answers.len().max(1))
        .sum::<usize>();
    trace.write(&Line::Iteration(Box::new(record)));
}

/// What a lost connection updates: the trace, the reconnection count and the deaths tally.
struct Lost<'a> {
    trace: &'a mut Trace,
    reconnects: &'a mut u32,
    deaths: &'a mut u32,
}

/// Observes the bot; when its connection is gone, connects again with backoff first.
/// `Err` is why the run must end.
async fn observe_or_reconnect(
    session: &mut Session,
    watchers: &Watchers,
    address: &str,
    options: &RunOptions,
    iteration: usize,
    Lost {
        trace,
        reconnects,
        deaths,
    }: Lost<'_>,
) -> Result<Observation, String> {
    let observer = &watchers.observer;
    match observer.observe(&session.bot) {
        Ok(observation) => return Ok(observation),
        Err(err) if session.bot.is_connected() => {
            return Err(format!("cannot observe the bot: {err}"));
        }
        Err(err) => {
            crate::cli::progress::say(&format!(
                "iteration {iteration}: the connection is lost ({err}); reconnecting"
            ));
            trace.write(&Line::Disconnected {
                iteration,
                reason: err.to_string(),
            });
        }
    }
    let started = Instant::now();
    let mut wait = options.reconnect_backoff;
    let mut last_error = String::new();
    for tries in 1..=options.reconnect_tries {
        tokio::time::sleep(wait).await;
        wait = (wait * 2).min(MAX_BACKOFF);
        match Session::open(address, options, session.engine.library(), watchers).await {
            Ok(fresh) => {
                *deaths += session.bot.deaths();
                *session = fresh;
                *reconnects += 1;
                crate::cli::progress::say(&format!(
                    "iteration {iteration}: reconnected after {tries} tries"
                ));
                trace.write(&Line::Reconnected {
                    iteration,
                    tries,
                    seconds: started.elapsed().as_secs_f64(),
                });
                return observer
                    .observe(&session.bot)
                    .map_err(|err| format!("cannot observe the bot: {err}"));
            }
            Err(err) => {
                tracing::warn!("reconnection {tries} of {}: {err}", options.reconnect_tries);
                last_error = err.to_string();
            }
        }
    }
    Err(format!(
        "the server at {address} went away and {} reconnection tries failed; the last: {last_error}",
        options.reconnect_tries
    ))
}

/// `text` cut to its first `limit` characters, with an ellipsis when cut.
fn first_chars(text: &str, limit: usize) -> String {
    match text.char_indices().nth(limit) {
        Some((at, _)) => format!("{}...", &text[..at]),
        None => text.to_string(),
    }
}
