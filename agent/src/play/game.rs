//! One run's game: what it sets up, each iteration as its named steps (observe, plan,
//! choose, act, judge, record) and the summary at its end. The state the steps share lives
//! in [`Game`], so each step reads as what it does rather than as the variables it threads.

use std::sync::Arc;
use std::time::{Duration, Instant};

use graph::SkillGraph;

use crate::cli::progress::{Progress, say};
use crate::commands::exec::ExecError;
use crate::inspector::{AgentEvent, InspectedMode, Inspector};
use crate::play::actor::{Actor, Choice};
use crate::play::connection::{Lost, Session, Watchers, observe_or_reconnect};
use crate::play::critic::Verdict;
use crate::play::observation::{InventoryDiff, Observation, Observer};
use crate::play::planner::{Decision, Planner, Task};
use crate::play::prompts::{CriticInput, History};
use crate::play::trace::{IterationRecord, Line, Trace};
use crate::play::{Hooks, Iteration, RunOptions, Summary};
use crate::retrieval::Retriever;
use crate::session::bundled_server::BundledServer;

/// Iterations in a row without a task before the run ends.
const IDLE_ITERATIONS: usize = 3;

/// Why an iteration's steps stopped before the last of them.
pub(super) enum Halt {
    /// This iteration is over; the next one begins.
    Next,
    /// The run ends, for this reason.
    End(String),
    /// The run ends before this iteration counted (the goal was already met): no line for it.
    Uncounted(String),
    /// The run cannot go on.
    Failed(ExecError),
}

impl From<ExecError> for Halt {
    fn from(err: ExecError) -> Halt {
        Halt::Failed(err)
    }
}

/// A run in play: what it was set up with and what it has done so far.
pub(super) struct Game<'a, H> {
    options: RunOptions,
    trace: &'a mut Trace,
    hooks: &'a mut H,
    started: Instant,
    startup_seconds: f64,
    model: String,
    graph: Arc<SkillGraph>,
    retriever: Retriever,
    address: String,
    /// Kept running while the game lasts, when the run started it.
    _bundled: Option<BundledServer>,
    watchers: Watchers,
    session: Session,
    planner: Planner,
    tasks: Tasks,
    last_skill: Option<String>,
    bar: Progress,
    /// The iteration under way, counting from 1.
    number: usize,
    ticks: u64,
    reconnects: u32,
    /// Iterations in a row that found no task.
    idle: usize,
    goal_met: bool,
    llm_calls: usize,
    /// Deaths on connections since lost; the live one counts its own.
    earlier_deaths: u32,
}

impl<'a, H: Hooks> Game<'a, H> {
    /// Loads the library, starts or finds the server, connects the bot, starts the engine
    /// (and the inspector, when asked for), writes the trace's first line and calls the
    /// hooks' `before_first`.
    pub(super) async fn set_up(
        options: RunOptions,
        trace: &'a mut Trace,
        hooks: &'a mut H,
    ) -> Result<Game<'a, H>, ExecError> {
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
        let model = options
            .llm
            .as_ref()
            .map(|llm| llm.model().to_string())
            .unwrap_or_else(|| "none: the embedded planner".into());
        let (bundled, address, bot) = crate::session::connect(
            options.server.as_deref(),
            options.world,
            &options.username,
            &options.auth,
        )
        .await?;
        let inspector = match &options.inspect {
            Some(inspect) => Some(
                Inspector::start(inspect, InspectedMode::Run, &options.username, &address).await?,
            ),
            None => None,
        };
        let watchers = Watchers {
            observer: Observer::default(),
            inspector,
        };
        let session = Session::new(bot, library, &watchers)?;
        trace.write(&Line::Start {
            goal: options.goal.as_deref(),
            mode: options.mode,
            model: &model,
            retriever: retriever.name(),
            retriever_note: retriever_note.as_deref(),
            server: &address,
        });
        hooks.before_first(&session.engine).await?;
        Ok(Game {
            planner: Planner::new(options.mode, options.goal.clone()),
            bar: Progress::new(options.max_iterations, "iterations"),
            options,
            trace,
            hooks,
            startup_seconds: started.elapsed().as_secs_f64(),
            started,
            model,
            graph,
            retriever,
            address,
            _bundled: bundled,
            watchers,
            session,
            tasks: Tasks::default(),
            last_skill: None,
            number: 0,
            ticks: 0,
            reconnects: 0,
            idle: 0,
            goal_met: false,
            llm_calls: 0,
            earlier_deaths: 0,
        })
    }

    /// Plays iterations until one ends the run; why it ended.
    pub(super) async fn play(&mut self) -> Result<String, ExecError> {
        loop {
            match self.iteration().await {
                Ok(()) | Err(Halt::Next) => {}
                Err(Halt::End(reason) | Halt::Uncounted(reason)) => return Ok(reason),
                Err(Halt::Failed(err)) => return Err(err),
            }
        }
    }

    /// One iteration: within the budget, observe, plan, choose, act, judge; its line is
    /// written whatever step ended it, unless it did not count or the run failed.
    async fn iteration(&mut self) -> Result<(), Halt> {
        self.within_budget()?;
        self.number += 1;
        let before = self.observe().await?;
        let mut record = IterationRecord::new(self.number, before.clone());
        let steps = self.steps(&before, &mut record).await;
        if !matches!(steps, Err(Halt::Uncounted(_) | Halt::Failed(_))) {
            self.record(record);
        }
        steps
    }

    async fn steps(
        &mut self,
        before: &Observation,
        record: &mut IterationRecord,
    ) -> Result<(), Halt> {
        let task = self.plan(before, record).await?;
        let choice = self.choose(&task, record).await?;
        let run = self.act(&choice, record).await?;
        let after = self.observe_after(&task, &choice, run, record)?;
        let verdict = self.judge(&task, &choice, before, &after, record).await;
        let success = verdict.success;
        self.learn(&task, &choice, &after, verdict, record);
        match success.then(|| self.planner.done(&task)).flatten() {
            Some(reason) => {
                self.goal_met = true;
                Err(Halt::End(reason))
            }
            None => Ok(()),
        }
    }

    /// Ends the run when its budget of iterations or of game ticks is spent.
    fn within_budget(&self) -> Result<(), Halt> {
        let options = &self.options;
        if self.number >= options.max_iterations {
            return Err(Halt::End(format!(
                "the budget of {} iterations is spent",
                options.max_iterations
            )));
        }
        match options.max_ticks.filter(|limit| self.ticks >= *limit) {
            Some(limit) => Err(Halt::End(format!(
                "the budget of {limit} game ticks is spent"
            ))),
            None => Ok(()),
        }
    }

    /// The bot as it stands, connecting again first when the connection was lost.
    async fn observe(&mut self) -> Result<Observation, Halt> {
        let lost = Lost {
            trace: &mut *self.trace,
            reconnects: &mut self.reconnects,
            deaths: &mut self.earlier_deaths,
        };
        let before = observe_or_reconnect(
            &mut self.session,
            &self.watchers,
            &self.address,
            &self.options,
            self.number,
            lost,
        )
        .await
        .map_err(Halt::End)?;
        self.watchers.publish(&AgentEvent::Observation {
            iteration: self.number,
            observation: &before,
        });
        self.watchers.publish(&AgentEvent::Inventory {
            items: before.inventory.clone(),
        });
        Ok(before)
    }

    /// The planner's next task.
    async fn plan(
        &mut self,
        before: &Observation,
        record: &mut IterationRecord,
    ) -> Result<Task, Halt> {
        let clock = Instant::now();
        let decision = self
            .planner
            .next(
                self.options.llm.as_ref(),
                &self.graph,
                &self.retriever,
                before,
                &self.tasks.history(),
                &mut record.exchanges,
            )
            .await;
        record.timings.plan = clock.elapsed().as_secs_f64();
        let task = match decision {
            Decision::Do(task) => task,
            Decision::GoalMet { reason } => {
                self.goal_met = true;
                self.number -= 1;
                return Err(Halt::Uncounted(reason));
            }
            Decision::Stop { reason } => {
                record.skipped = Some(reason.clone());
                return Err(Halt::End(reason));
            }
            Decision::Skip { reason } => {
                self.idle += 1;
                record.skipped = Some(reason.clone());
                say(&format!("iteration {}: {reason}", self.number));
                return Err(match self.idle >= IDLE_ITERATIONS {
                    true => Halt::End(format!(
                        "no task for {IDLE_ITERATIONS} iterations in a row; the last time: {reason}"
                    )),
                    false => Halt::Next,
                });
            }
        };
        self.idle = 0;
        self.watchers.publish(&AgentEvent::Task {
            iteration: self.number,
            task: &task.text,
            skill: task.skill.as_deref(),
        });
        record.task = Some(task.clone());
        Ok(task)
    }

    /// The actor's skill for `task`; a task no skill fits fails.
    async fn choose(&mut self, task: &Task, record: &mut IterationRecord) -> Result<Choice, Halt> {
        let actor = Actor {
            llm: self.options.llm.as_ref(),
            graph: &self.graph,
            retriever: &self.retriever,
            top_k: self.options.top_k,
        };
        let clock = Instant::now();
        let choice = actor
            .choose(
                task,
                self.last_skill.as_deref(),
                self.tasks.critique.as_deref(),
                &mut record.exchanges,
            )
            .await;
        record.timings.act = clock.elapsed().as_secs_f64();
        let choice = match choice {
            Ok(choice) => choice,
            Err(reason) => {
                say(&format!(
                    "iteration {}: {}: {reason}",
                    self.number, task.text
                ));
                self.tasks.failed(task, reason.clone(), &mut self.planner);
                record.skipped = Some(reason);
                return Err(Halt::Next);
            }
        };
        self.watchers.publish(&AgentEvent::Choice {
            iteration: self.number,
            skill: &choice.skill,
            args: &choice.args,
            chosen_by: choice.chosen_by,
            candidates: &choice.candidates,
        });
        Ok(choice)
    }

    /// Runs the chosen skill, its prerequisites first, within the task's limit.
    async fn act(
        &mut self,
        choice: &Choice,
        record: &mut IterationRecord,
    ) -> Result<engine::ResolvedRun, Halt> {
        let limit = task_limit(&self.options, self.ticks);
        let clock = Instant::now();
        let run = self
            .session
            .engine
            .run_resolved(&choice.skill, choice.args.clone(), limit)
            .await
            .map_err(ExecError::from)?;
        record.timings.run = clock.elapsed().as_secs_f64();
        Ok(run)
    }

    /// The bot after the skill, and the game ticks the skill took; the record keeps the
    /// choice and the run. A server gone during the skill fails the task (the next
    /// iteration connects again).
    fn observe_after(
        &mut self,
        task: &Task,
        choice: &Choice,
        run: engine::ResolvedRun,
        record: &mut IterationRecord,
    ) -> Result<Observation, Halt> {
        record.choice = Some(choice.clone());
        record.run = Some(run);
        let after = match self.watchers.observer.observe(&self.session.bot) {
            Ok(after) => after,
            Err(err) => {
                let reason = format!("{}: {err}", choice.skill);
                say(&format!("iteration {}: {reason}", self.number));
                self.tasks.failed(task, reason, &mut self.planner);
                return Err(Halt::Next);
            }
        };
        record.ticks = match (record.observation.status.world_age, after.status.world_age) {
            (Some(was), Some(is)) if is >= was => is - was,
            _ => (record.timings.run * 20.0) as u64,
        };
        self.ticks += record.ticks;
        record.inventory_diff = Some(InventoryDiff::between(
            &record.observation.inventory,
            &after.inventory,
        ));
        Ok(after)
    }

    /// The critic's verdict on what ran: the model's, or the embedded critic's without one.
    async fn judge(
        &mut self,
        task: &Task,
        choice: &Choice,
        before: &Observation,
        after: &Observation,
        record: &mut IterationRecord,
    ) -> Verdict {
        let outcome = &record.run.as_ref().expect("acted").outcome;
        let diff = record.inventory_diff.as_ref().expect("observed after");
        let report = match &outcome.error {
            Some(error) => format!("failed: {}", error.message),
            None => format!(
                "returned {}; said: {}",
                outcome.result,
                outcome.chat.join(" | ")
            ),
        };
        let input = CriticInput {
            task: &task.text,
            skill: &choice.skill,
            report: &report,
            before,
            after,
            diff,
        };
        let error = outcome.error.as_ref().map(|error| error.message.as_str());
        let clock = Instant::now();
        let verdict = crate::play::critic::judge(
            self.options.llm.as_ref(),
            &self.graph,
            &input,
            outcome.success,
            error,
            &mut record.exchanges,
        )
        .await;
        record.timings.critique = clock.elapsed().as_secs_f64();
        self.watchers.publish(&AgentEvent::Verdict {
            iteration: self.number,
            task: &task.text,
            success: verdict.success,
            critique: &verdict.critique,
        });
        verdict
    }

    /// What the verdict teaches: the task done or failed (a failure says why on its line,
    /// the critique cut to a line's length), the skill last run, and the hooks told.
    fn learn(
        &mut self,
        task: &Task,
        choice: &Choice,
        after: &Observation,
        verdict: Verdict,
        record: &mut IterationRecord,
    ) {
        let done = match verdict.success {
            true => "done".to_string(),
            false => format!("failed: {}", first_chars(&verdict.critique, 160)),
        };
        let diff = record.inventory_diff.as_ref().expect("observed after");
        self.bar.finished(&format!(
            "iteration {}: {} -> {} {done} ({:.1} s) {}",
            self.number,
            task.text,
            choice.skill,
            record.timings.run,
            diff.describe()
        ));
        match verdict.success {
            true => self.tasks.done(task),
            false => self
                .tasks
                .failed(task, verdict.critique.clone(), &mut self.planner),
        }
        self.last_skill = Some(choice.skill.clone());
        self.hooks.after_iteration(&Iteration {
            number: self.number,
            after,
            outcome: &record.run.as_ref().expect("acted").outcome,
            bot: &self.session.bot,
            travelled: self.watchers.observer.travelled(),
            seconds: self.started.elapsed().as_secs_f64(),
        });
        record.verdict = Some(verdict);
    }

    /// Writes the iteration's line to the trace, counting the questions it asked the model.
    fn record(&mut self, record: IterationRecord) {
        self.llm_calls += record
            .exchanges
            .iter()
            .map(|exchange| exchange.answers.len().max(1))
            .sum::<usize>();
        self.trace.write(&Line::Iteration(Box::new(record)));
    }

    /// After the last iteration: the hooks' `after_last`, the last look at the bot, the
    /// disconnection and the summary.
    pub(super) async fn finish(self, ended: String) -> Result<Summary, ExecError> {
        self.hooks.after_last(&self.session.engine).await?;
        let last = self.watchers.observer.observe(&self.session.bot).ok();
        self.hooks.ended(last.as_ref());
        let (final_inventory, final_health) = match last {
            Some(last) => (last.inventory, last.status.health),
            None => Default::default(),
        };
        let goal_met = self.goal_met
            || self.planner.target().is_some_and(|target| {
                final_inventory
                    .get(&target.item)
                    .is_some_and(|count| *count >= target.count)
            });
        self.session.bot.disconnect();
        let summary = Summary {
            goal: self.options.goal.clone(),
            mode: self.options.mode,
            model: self.model,
            retriever: self.retriever.name().into(),
            server: self.address,
            goal_met,
            ended,
            iterations: self.number,
            completed: self.tasks.completed,
            failed: self.tasks.failed,
            reconnects: self.reconnects,
            llm_calls: self.llm_calls,
            seconds: self.started.elapsed().as_secs_f64(),
            startup_seconds: self.startup_seconds,
            ticks: self.ticks,
            final_inventory,
            final_health,
            deaths: self.earlier_deaths + self.session.bot.deaths(),
        };
        self.watchers.publish(&AgentEvent::RunEnded {
            goal_met: summary.goal_met,
            ended: &summary.ended,
            iterations: summary.iterations,
            completed: &summary.completed,
            failed: &summary.failed,
        });
        Ok(summary)
    }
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

/// `text` cut to its first `limit` characters, with an ellipsis when cut.
fn first_chars(text: &str, limit: usize) -> String {
    match text.char_indices().nth(limit) {
        Some((at, _)) => format!("{}...", &text[..at]),
        None => text.to_string(),
    }
}
