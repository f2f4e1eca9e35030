//! The engine: a deno_core runtime on a thread of its own, fed skill runs over a channel.
//! This file is the handle callers hold ([`Engine`]); `host.rs` is what lives on the engine
//! thread (the JavaScript runtime, the library it evaluated, one run at a time);
//! `deferred.rs` evaluates the skill files that can wait on their first use;
//! `watchdog.rs` stops what the event loop cannot (a skill spinning in synchronous code).

pub(crate) mod deferred;
mod host;
mod watchdog;

use std::sync::Arc;
use std::time::Duration;

use tokio::sync::{mpsc, oneshot};

use crate::{BotBackend, EngineEvent, Limits, LoadError, RunOutcome, SkillLibrary};
use host::SkillHost;
use watchdog::Stopper;

/// Jobs waiting for the engine thread at most.
const JOB_QUEUE: usize = 16;

/// Told of each engine event as it happens, on the caller's task; must not block.
type Listener = Box<dyn Fn(&EngineEvent) + Send + Sync>;

#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    #[error("the JavaScript runtime failed to start: {0}")]
    Start(String),
    #[error(transparent)]
    Load(#[from] LoadError),
    #[error("the engine thread has stopped")]
    Stopped,
}

enum Job {
    Run {
        skill: String,
        args: Vec<serde_json::Value>,
        limit: Duration,
        /// Told once the run is the engine's current one (`stop` reaches it from then on).
        started: oneshot::Sender<()>,
        reply: oneshot::Sender<RunOutcome>,
    },
    Swap {
        library: SkillLibrary,
        reply: oneshot::Sender<Result<Vec<String>, LoadError>>,
    },
    HeapUsed {
        reply: oneshot::Sender<usize>,
    },
}

/// A handle to the engine thread; dropping it stops the thread once the current run ends.
pub struct Engine {
    jobs: mpsc::Sender<Job>,
    pub(crate) backend: Arc<dyn BotBackend>,
    bot_api: graph::BotApi,
    library: parking_lot::RwLock<SkillLibrary>,
    current: CurrentRun,
    listeners: parking_lot::RwLock<Vec<Listener>>,
}

/// How to stop the run in progress from outside the engine thread.
type CurrentRun = Arc<parking_lot::Mutex<Option<Stopper>>>;

impl Engine {
    /// Starts the engine thread, loads `library` into it and waits until it is ready.
    pub fn start(
        backend: Arc<dyn BotBackend>,
        library: SkillLibrary,
    ) -> Result<Engine, EngineError> {
        Engine::start_with(backend, library, Limits::default())
    }

    /// [`Engine::start`] under `limits` in place of the process's default ones.
    pub fn start_with(
        backend: Arc<dyn BotBackend>,
        library: SkillLibrary,
        limits: Limits,
    ) -> Result<Engine, EngineError> {
        // Callers wait for their job's reply, so more than a few waiting means many callers:
        // they wait their turn to queue rather than grow the queue without bound.
        let (jobs, mut job_rx) = mpsc::channel(JOB_QUEUE);
        let (ready_tx, ready_rx) = std::sync::mpsc::channel();
        let thread_backend = backend.clone();
        let thread_library = library.clone();
        let current = CurrentRun::default();
        let thread_current = current.clone();
        std::thread::Builder::new()
            .name("odyssey-js".into())
            // Room beyond QuickJS's own 1 MiB stack limit, so deep recursion in a skill ends
            // in its RangeError rather than in the thread's guard page.
            .stack_size(8 * 1024 * 1024)
            .spawn(move || {
                let runtime = match tokio::runtime::Builder::new_current_thread()
                    .enable_all()
                    .build()
                {
                    Ok(runtime) => runtime,
                    Err(err) => {
                        return drop(ready_tx.send(Err(EngineError::Start(err.to_string()))));
                    }
                };
                runtime.block_on(async move {
                    let mut host = match SkillHost::new(
                        thread_backend.clone(),
                        &thread_library,
                        thread_current.clone(),
                        limits,
                    ) {
                            Ok((host, bot_api)) => {
                                let _ = ready_tx.send(Ok(bot_api));
                                host
                            }
                            Err(err) => return drop(ready_tx.send(Err(err))),
                        };
                    while let Some(job) = job_rx.recv().await {
                        match job {
                            Job::Run {
                                skill,
                                args,
                                limit,
                                started,
                                reply,
                            } => {
                                let outcome = host.run(&skill, args, limit, started).await;
                                if host.starved(&outcome) {
                                    // Built from the library it already evaluated once, so
                                    // only a machine out of memory itself can fail this.
                                    let library = host.library().clone();
                                    drop(host);
                                    host = match SkillHost::new(
                                        thread_backend.clone(),
                                        &library,
                                        thread_current.clone(),
                                        limits,
                                    ) {
                                        Ok((host, _)) => host,
                                        Err(err) => {
                                            tracing::error!("the engine could not restart its JavaScript after {skill} ran out of memory: {err}");
                                            return;
                                        }
                                    };
                                    tracing::warn!("{skill} ran out of memory and left the heap full: the engine's JavaScript was started afresh (skills' global state is gone)");
                                }
                                let _ = reply.send(outcome);
                            }
                            Job::Swap { library, reply } => {
                                let _ = reply.send(host.swap(&library));
                            }
                            Job::HeapUsed { reply } => {
                                let _ = reply.send(host.heap_used());
                            }
                        }
                    }
                });
            })
            .map_err(|err| EngineError::Start(err.to_string()))?;
        let bot_api = ready_rx.recv().map_err(|_| EngineError::Stopped)??;
        let listeners = parking_lot::RwLock::new(Vec::new());
        Ok(Engine {
            jobs,
            backend,
            bot_api,
            library: parking_lot::RwLock::new(library),
            current,
            listeners,
        })
    }

    /// Calls `listener` with what the engine does from now on (skills started and ended,
    /// prerequisite plans), in order, as it happens; it must return quickly.
    pub fn on_event(&self, listener: impl Fn(&EngineEvent) + Send + Sync + 'static) {
        self.listeners.write().push(Box::new(listener));
    }

    pub(crate) fn emit(&self, event: EngineEvent) {
        for listener in self.listeners.read().iter() {
            listener(&event);
        }
    }

    /// Stops the skill running now, if one is: it fails with [`SkillErrorKind::Stopped`], and
    /// a resolved run it belongs to fails with it. False when nothing was running.
    pub fn stop(&self) -> bool {
        match &*self.current.lock() {
            Some(stopper) => {
                stopper.stop();
                true
            }
            None => false,
        }
    }

    /// Runs one skill with `args`, stopping it once `limit` has passed.
    pub async fn run(
        &self,
        skill: &str,
        args: Vec<serde_json::Value>,
        limit: Duration,
    ) -> Result<RunOutcome, EngineError> {
        let (reply, outcome) = oneshot::channel();
        let (started, running) = oneshot::channel();
        self.jobs
            .send(Job::Run {
                skill: skill.to_string(),
                args: args.clone(),
                limit,
                started,
                reply,
            })
            .await
            .map_err(|_| EngineError::Stopped)?;
        // Said once the engine thread holds the run, so that a listener's `stop` (a viewer
        // that saw it start) finds it; a skill that is not there is said to start all the
        // same, before it fails.
        let _ = running.await;
        self.emit(EngineEvent::SkillStarted {
            skill: skill.to_string(),
            args,
        });
        let outcome = outcome.await.map_err(|_| EngineError::Stopped)?;
        self.emit(EngineEvent::ended(&outcome));
        Ok(outcome)
    }

    /// Makes `library` the one the next runs use and returns the skills that changed (added,
    /// removed, or in a file that is new or whose path or text changed). A run in progress
    /// finishes first, on the code it started with; skills' global state and the connection
    /// stay. When the new code fails to evaluate, the old library stays active.
    pub async fn swap(&self, library: SkillLibrary) -> Result<Vec<String>, EngineError> {
        let (reply, done) = oneshot::channel();
        self.jobs
            .send(Job::Swap {
                library: library.clone(),
                reply,
            })
            .await
            .map_err(|_| EngineError::Stopped)?;
        let changed = done.await.map_err(|_| EngineError::Stopped)??;
        *self.library.write() = library;
        Ok(changed)
    }

    /// The bytes the JavaScript heap holds once its garbage is collected: the library's and
    /// the skills' globals (what [`Limits::memory`] bounds).
    pub async fn heap_used(&self) -> Result<usize, EngineError> {
        let (reply, used) = oneshot::channel();
        self.jobs
            .send(Job::HeapUsed { reply })
            .await
            .map_err(|_| EngineError::Stopped)?;
        used.await.map_err(|_| EngineError::Stopped)
    }

    /// The members the skills' `bot` has (`odyssey check` holds skills to them), from an engine
    /// on the in-memory bot started for this.
    pub fn describe_bot() -> Result<graph::BotApi, EngineError> {
        let engine = Engine::start(
            Arc::new(crate::fake_backend::FakeBot::new()),
            SkillLibrary::empty(),
        )?;
        Ok(engine.bot_api.clone())
    }

    /// The library now active.
    pub fn library(&self) -> SkillLibrary {
        self.library.read().clone()
    }
}
