//! The engine: a deno_core runtime on a thread of its own, fed skill runs over a channel.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use deno_core::error::{CoreErrorKind, JsError};
use deno_core::{JsRuntime, PollEventLoopOptions, RuntimeOptions, serde_v8, v8};
use tokio::sync::{mpsc, oneshot};
use tokio_util::sync::CancellationToken;

use crate::ops::{Backend, RunScope};
use crate::{
    BotBackend, EngineEvent, LoadError, RunOutcome, SkillError, SkillErrorKind, SkillLibrary,
    js_modules,
};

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
        reply: oneshot::Sender<RunOutcome>,
    },
    Swap {
        library: SkillLibrary,
        reply: oneshot::Sender<Result<Vec<String>, LoadError>>,
    },
}

/// A handle to the engine thread; dropping it stops the thread once the current run ends.
pub struct Engine {
    jobs: mpsc::UnboundedSender<Job>,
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
        let (jobs, mut job_rx) = mpsc::unbounded_channel();
        let (ready_tx, ready_rx) = std::sync::mpsc::channel();
        let thread_backend = backend.clone();
        let thread_library = library.clone();
        let current = CurrentRun::default();
        let thread_current = current.clone();
        std::thread::Builder::new()
            .name("odyssey-js".into())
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
                    let mut host =
                        match SkillHost::new(thread_backend, &thread_library, thread_current) {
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
                                reply,
                            } => {
                                let _ = reply.send(host.run(&skill, args, limit).await);
                            }
                            Job::Swap { library, reply } => {
                                let _ = reply.send(host.swap(&library));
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
        self.emit(EngineEvent::SkillStarted {
            skill: skill.to_string(),
            args: args.clone(),
        });
        self.jobs
            .send(Job::Run {
                skill: skill.to_string(),
                args,
                limit,
                reply,
            })
            .map_err(|_| EngineError::Stopped)?;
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
            .map_err(|_| EngineError::Stopped)?;
        let changed = done.await.map_err(|_| EngineError::Stopped)??;
        *self.library.write() = library;
        Ok(changed)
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

/// The JS runtime and what it has loaded; lives on the engine thread.
struct SkillHost {
    runtime: JsRuntime,
    backend: Arc<dyn BotBackend>,
    invoke: v8::Global<v8::Function>,
    /// The library evaluated: its files and sources (a swap evaluates only what changed), the
    /// file each skill comes from, and the problems that say why a skill asked for is missing.
    library: SkillLibrary,
    current: CurrentRun,
}

impl SkillHost {
    /// The host with `library` loaded, and the members of its bot.
    fn new(
        backend: Arc<dyn BotBackend>,
        library: &SkillLibrary,
        current: CurrentRun,
    ) -> Result<(SkillHost, graph::BotApi), EngineError> {
        let mut extension = crate::ops::odyssey::init();
        extension.esm_files = Cow::Owned(js_modules::sources());
        extension.esm_entry_point = Some(js_modules::ENTRY_POINT);
        let op_backend = backend.clone();
        extension.op_state_fn = Some(Box::new(move |state| {
            state.put(Backend(op_backend));
            state.put(RunScope::default());
        }));
        let mut runtime = JsRuntime::try_new(RuntimeOptions {
            extensions: vec![extension],
            ..Default::default()
        })
        .map_err(|err| EngineError::Start(err.to_string()))?;
        let invoke = take_invoke_function(&mut runtime)?;
        let bot_api = take_bot_api(&mut runtime)?;
        let mut host = SkillHost {
            runtime,
            backend,
            invoke,
            library: SkillLibrary::empty(),
            current,
        };
        host.swap(library)?;
        Ok((host, bot_api))
    }

    /// Evaluates the files of `library` that are new or changed, in the shared global scope so
    /// skills call each other by name, and forgets skills it no longer has. Everything else in
    /// the global scope, and the bot, stay as they are.
    fn swap(&mut self, library: &SkillLibrary) -> Result<Vec<String>, LoadError> {
        let files = &library.graph.library.files;
        let active = self.library.graph.clone();
        let unchanged: std::collections::HashSet<(&std::path::Path, &str)> = active
            .library
            .files
            .iter()
            .map(|file| (file.path.as_path(), file.source.as_str()))
            .collect();
        let edited: Vec<&graph::SourceFile> = files
            .iter()
            .filter(|file| !unchanged.contains(&(file.path.as_path(), file.source.as_str())))
            .collect();
        // A name defined in several files is the last one's (as in Voyager's evaluator), so
        // a name whose winning file is another now (its newer version deleted, say) changed.
        let winners: BTreeMap<&str, &std::path::Path> = library
            .graph
            .library
            .skills
            .values()
            .map(|skill| (skill.name.as_str(), skill.file.as_path()))
            .collect();
        let mut changed_skills: std::collections::BTreeSet<String> = edited
            .iter()
            .flat_map(|file| file.functions.iter().cloned())
            .collect();
        changed_skills.extend(
            winners
                .iter()
                .filter(|(name, file)| {
                    active.skill(name).map(|skill| skill.file.as_path()) != Some(**file)
                })
                .map(|(name, _)| name.to_string()),
        );
        // Every file defining a changed name is evaluated again, in load order, so the
        // winner's definition is the one left in the global scope.
        let changed: Vec<&graph::SourceFile> = files
            .iter()
            .filter(|file| {
                file.functions
                    .iter()
                    .any(|name| changed_skills.contains(name))
            })
            .collect();
        // Declarations are hoisted, so a file that throws half-way has already replaced its
        // functions: keep the old ones to put back.
        let replaced: Vec<(String, Option<v8::Global<v8::Value>>)> = changed
            .iter()
            .flat_map(|file| file.functions.iter())
            .map(|name| (name.clone(), self.global(name)))
            .collect();
        if let Err(err) = self.evaluate(&changed) {
            for (name, old) in replaced {
                self.set_global(&name, old);
            }
            return Err(err);
        }
        let gone: Vec<String> = active
            .library
            .names()
            .filter(|name| !winners.contains_key(name))
            .map(str::to_string)
            .collect();
        for name in &gone {
            self.set_global(name, None);
        }
        changed_skills.extend(gone);
        for skill in library.graph.library.skills.values() {
            self.attach_meta(&skill.name, &skill.meta);
        }
        self.library = library.clone();
        Ok(changed_skills.into_iter().collect())
    }

    fn evaluate(&mut self, files: &[&graph::SourceFile]) -> Result<(), LoadError> {
        for file in files {
            self.runtime
                .execute_script(file.path.display().to_string(), file.source.clone())
                .map_err(|err| script_error(&file.path, &err))?;
            if let Some(name) = file
                .functions
                .iter()
                .find(|name| !self.global_is_function(name))
            {
                return Err(LoadError::MissingFunction {
                    path: file.path.clone(),
                    name: name.clone(),
                });
            }
        }
        Ok(())
    }

    fn global(&mut self, name: &str) -> Option<v8::Global<v8::Value>> {
        deno_core::scope!(scope, &mut self.runtime);
        let global = scope.get_current_context().global(scope);
        let key = v8::String::new(scope, name)?;
        let value = global
            .get(scope, key.into())
            .filter(|value| !value.is_undefined())?;
        Some(v8::Global::new(scope, value))
    }

    /// Sets a global (to `undefined` for `None`: global function declarations cannot be deleted).
    fn set_global(&mut self, name: &str, value: Option<v8::Global<v8::Value>>) {
        deno_core::scope!(scope, &mut self.runtime);
        let global = scope.get_current_context().global(scope);
        let Some(key) = v8::String::new(scope, name) else {
            return;
        };
        let value = match value {
            Some(value) => v8::Local::new(scope, value),
            None => v8::undefined(scope).into(),
        };
        global.set(scope, key.into(), value);
    }

    /// `NAME.meta` is the skill's declared metadata, for skills that want to read it.
    fn attach_meta(&mut self, name: &str, meta: &graph::SkillMeta) {
        deno_core::scope!(scope, &mut self.runtime);
        let global = scope.get_current_context().global(scope);
        let (Some(key), Some(meta_key)) =
            (v8::String::new(scope, name), v8::String::new(scope, "meta"))
        else {
            return;
        };
        let Some(function) = global
            .get(scope, key.into())
            .filter(|value| value.is_function())
        else {
            return;
        };
        let Ok(function) = v8::Local::<v8::Object>::try_from(function) else {
            return;
        };
        if let Ok(value) = serde_v8::to_v8(scope, meta) {
            function.set(scope, meta_key.into(), value);
        }
    }

    fn global_is_function(&mut self, name: &str) -> bool {
        deno_core::scope!(scope, &mut self.runtime);
        let global = scope.get_current_context().global(scope);
        let Some(key) = v8::String::new(scope, name) else {
            return false;
        };
        global
            .get(scope, key.into())
            .is_some_and(|value| value.is_function())
    }

    async fn run(
        &mut self,
        skill: &str,
        args: Vec<serde_json::Value>,
        limit: Duration,
    ) -> RunOutcome {
        let started = Instant::now();
        let finish = |result: Result<serde_json::Value, SkillError>, scope: RunScope| {
            let (result, error) = match result {
                Ok(value) => (value, None),
                Err(err) => (serde_json::Value::Null, Some(err)),
            };
            let RunScope { chat, log, .. } = scope;
            RunOutcome {
                skill: skill.to_string(),
                success: error.is_none(),
                result,
                error,
                chat,
                log,
                elapsed: started.elapsed(),
            }
        };
        if self.library.graph.skill(skill).is_none() {
            return finish(Err(self.unknown_skill(skill)), RunScope::default());
        }

        self.backend.discard_events();
        let cancel = CancellationToken::new();
        self.runtime.op_state().borrow_mut().put(RunScope {
            skill: skill.to_string(),
            cancel: cancel.clone(),
            ..RunScope::default()
        });
        self.runtime.v8_isolate().cancel_terminate_execution();
        let watchdog = Watchdog::arm(self.runtime.v8_isolate().thread_safe_handle(), limit);
        let stopper = watchdog.stopper();
        *self.current.lock() = Some(stopper.clone());

        let outcome = self.call_skill(skill, args, limit, &stopper.stopped).await;

        self.current.lock().take();
        let fired = watchdog.disarm();
        cancel.cancel();
        // A terminated isolate stays terminated until told otherwise (QuickJS's flag is sticky).
        self.runtime.v8_isolate().cancel_terminate_execution();
        let result = match (outcome, fired) {
            (Some(result), None) => result,
            (_, Some(Alarm::Stop)) => {
                self.backend.stop_actions();
                Err(SkillError::new(
                    SkillErrorKind::Stopped,
                    format!("{skill} was stopped on request"),
                ))
            }
            _ => {
                self.backend.stop_actions();
                Err(SkillError::new(
                    SkillErrorKind::Timeout,
                    format!(
                        "{skill} did not finish within {:.1} s and was stopped",
                        limit.as_secs_f64()
                    ),
                ))
            }
        };
        let scope = std::mem::take(
            self.runtime
                .op_state()
                .borrow_mut()
                .borrow_mut::<RunScope>(),
        );
        finish(result, scope)
    }

    /// Calls the skill and drives the event loop until it settles; `None` when `limit` passed
    /// or it was stopped.
    async fn call_skill(
        &mut self,
        skill: &str,
        args: Vec<serde_json::Value>,
        limit: Duration,
        stopped: &CancellationToken,
    ) -> Option<Result<serde_json::Value, SkillError>> {
        let voyager_format = self
            .library
            .graph
            .skill(skill)
            .is_some_and(|found| found.format == graph::Format::Voyager);
        let call_args = {
            deno_core::scope!(scope, &mut self.runtime);
            let name = serde_v8::to_v8(scope, skill).expect("a string converts");
            let args = serde_v8::to_v8(scope, &args).expect("JSON converts");
            let voyager_format = v8::Boolean::new(scope, voyager_format);
            [
                v8::Global::new(scope, name),
                v8::Global::new(scope, args),
                v8::Global::new(scope, v8::Local::<v8::Value>::from(voyager_format)),
            ]
        };
        let call = self.runtime.call_with_args(&self.invoke, &call_args);
        let settled = tokio::select! {
            settled = self.runtime.with_event_loop_promise(Box::pin(call), PollEventLoopOptions::default()) => settled,
            () = tokio::time::sleep(limit) => return None,
            () = stopped.cancelled() => return None,
        };
        Some(match settled {
            Ok(value) => {
                deno_core::scope!(scope, &mut self.runtime);
                let value = v8::Local::new(scope, value);
                Ok(serde_v8::from_v8(scope, value).unwrap_or(serde_json::Value::Null))
            }
            Err(err) => Err(match err.into_kind() {
                CoreErrorKind::Js(js) => self.skill_error(&js),
                CoreErrorKind::PendingPromiseResolution => SkillError::new(
                    SkillErrorKind::NeverSettles,
                    format!(
                        "{skill} awaits a promise that nothing can settle (no bot action, timer or event is pending)"
                    ),
                ),
                other => SkillError::new(SkillErrorKind::Threw, other.to_string()),
            }),
        })
    }

    fn unknown_skill(&self, skill: &str) -> SkillError {
        if let Some(problem) = self.library.left_out(skill) {
            return SkillError::new(
                SkillErrorKind::UnknownSkill,
                format!("no skill named {skill}: its file was left out for its errors: {problem}"),
            );
        }
        let closest = graph::closest_names(skill, self.library.names());
        let hint = if closest.is_empty() {
            format!(
                "{} skills are loaded",
                self.library.graph.library.skills.len()
            )
        } else {
            format!("did you mean {}?", closest.join(", "))
        };
        SkillError::new(
            SkillErrorKind::UnknownSkill,
            format!("no skill named {skill}; {hint}"),
        )
    }

    /// Places a thrown error at the innermost frame that lies in a skill file.
    fn skill_error(&self, js: &JsError) -> SkillError {
        let frame = js.frames.iter().find(|frame| {
            frame.file_name.as_deref().is_some_and(|file| {
                self.library
                    .graph
                    .library
                    .skills
                    .values()
                    .any(|skill| skill.file.as_os_str() == file)
            })
        });
        SkillError {
            kind: SkillErrorKind::Threw,
            message: js
                .exception_message
                .trim_start_matches("Uncaught (in promise) ")
                .trim_start_matches("Uncaught ")
                .to_string(),
            file: frame.and_then(|frame| frame.file_name.clone()),
            line: frame
                .and_then(|frame| frame.line_number)
                .map(|line| line as u32),
            column: frame
                .and_then(|frame| frame.column_number)
                .map(|column| column as u32),
            stack: js.stack.clone(),
        }
    }
}

/// Takes a value the bootstrap left for the engine under `name`, removing it from the skills'
/// global scope.
fn take_global(runtime: &mut JsRuntime, name: &str) -> Result<v8::Global<v8::Value>, EngineError> {
    let script = format!(
        "(() => {{ const value = globalThis.{name}; delete globalThis.{name}; return value; }})()"
    );
    runtime
        .execute_script("<odyssey>", script)
        .map_err(|err| EngineError::Start(err.to_string()))
}

/// The bootstrap's invoke function.
fn take_invoke_function(runtime: &mut JsRuntime) -> Result<v8::Global<v8::Function>, EngineError> {
    let invoke = take_global(runtime, "__odysseyInvoke")?;
    deno_core::scope!(scope, runtime);
    let local = v8::Local::new(scope, invoke);
    let function = v8::Local::<v8::Function>::try_from(local)
        .map_err(|_| EngineError::Start("the bootstrap defined no invoke function".into()))?;
    Ok(v8::Global::new(scope, function))
}

/// The bootstrap's description of the bot's members.
fn take_bot_api(runtime: &mut JsRuntime) -> Result<graph::BotApi, EngineError> {
    let described = take_global(runtime, "__odysseyBotApi")?;
    deno_core::scope!(scope, runtime);
    let local = v8::Local::new(scope, described);
    serde_v8::from_v8(scope, local)
        .map_err(|err| EngineError::Start(format!("the bootstrap's bot description: {err}")))
}

/// A syntax or top-level error while loading a skill file, placed at its line.
fn script_error(path: &std::path::Path, err: &JsError) -> LoadError {
    let file = path.display().to_string();
    let frame = err
        .frames
        .iter()
        .find(|frame| frame.file_name.as_deref() == Some(file.as_str()));
    let (line, column) = match frame {
        Some(frame) => (
            frame.line_number.unwrap_or(0) as u32,
            frame.column_number.unwrap_or(0) as u32,
        ),
        None => {
            location_in_stack(err.stack.as_deref().unwrap_or_default(), &file).unwrap_or((0, 0))
        }
    };
    LoadError::Script {
        path: path.to_path_buf(),
        line,
        column,
        message: err.exception_message.clone(),
    }
}

/// Finds `FILE:LINE[:COL]` in a stack text (QuickJS reports syntax errors this way).
fn location_in_stack(stack: &str, file: &str) -> Option<(u32, u32)> {
    let rest = &stack[stack.find(file)? + file.len()..];
    let mut numbers = rest.strip_prefix(':')?.split(|c: char| !c.is_ascii_digit());
    let line = numbers.next()?.parse().ok()?;
    let column = numbers.next().and_then(|n| n.parse().ok()).unwrap_or(0);
    Some((line, column))
}

/// Stops a skill stuck in synchronous code: a second thread terminates the isolate at the
/// deadline or when told to stop, which interrupts even `while (true) {}`.
struct Watchdog {
    alarm: std::sync::mpsc::Sender<Alarm>,
    fired: Arc<parking_lot::Mutex<Option<Alarm>>>,
    stopped: CancellationToken,
    thread: std::thread::JoinHandle<()>,
}

/// Stops the run a watchdog guards, from any thread.
#[derive(Clone)]
struct Stopper {
    alarm: std::sync::mpsc::Sender<Alarm>,
    /// Cancelled by a stop, for the async side, which may be awaiting an action.
    stopped: CancellationToken,
}

impl Stopper {
    fn stop(&self) {
        self.stopped.cancel();
        let _ = self.alarm.send(Alarm::Stop);
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Alarm {
    Disarm,
    Stop,
    Deadline,
}

impl Watchdog {
    fn arm(isolate: v8::IsolateHandle, limit: Duration) -> Watchdog {
        let (alarm, alarms) = std::sync::mpsc::channel::<Alarm>();
        let fired = Arc::new(parking_lot::Mutex::new(None));
        let flag = fired.clone();
        let thread = std::thread::spawn(move || {
            let alarm = match alarms.recv_timeout(limit) {
                Ok(alarm) => alarm,
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => Alarm::Deadline,
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => Alarm::Disarm,
            };
            if alarm != Alarm::Disarm {
                *flag.lock() = Some(alarm);
                isolate.terminate_execution();
            }
        });
        Watchdog {
            alarm,
            fired,
            stopped: CancellationToken::new(),
            thread,
        }
    }

    fn stopper(&self) -> Stopper {
        Stopper {
            alarm: self.alarm.clone(),
            stopped: self.stopped.clone(),
        }
    }

    /// Stops the watchdog; what made it fire, when it had.
    fn disarm(self) -> Option<Alarm> {
        let _ = self.alarm.send(Alarm::Disarm);
        let _ = self.thread.join();
        *self.fired.lock()
    }
}

#[cfg(test)]
mod tests {
    use super::location_in_stack;

    #[test]
    fn finds_line_and_column_after_the_file_name() {
        let stack = "SyntaxError: unexpected token\n    at /skills/broken.js:3:7\n";
        assert_eq!(location_in_stack(stack, "/skills/broken.js"), Some((3, 7)));
        assert_eq!(location_in_stack(stack, "/skills/other.js"), None);
    }
}
