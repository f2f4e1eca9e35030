//! The engine: a deno_core runtime on a thread of its own, fed skill runs over a channel.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use deno_core::error::{CoreErrorKind, JsError};
use deno_core::{JsRuntime, PollEventLoopOptions, RuntimeOptions, serde_v8, v8};
use tokio::sync::{mpsc, oneshot};
use tokio_util::sync::CancellationToken;

use crate::ops::{Backend, RunScope};
use crate::skills::closest_names;
use crate::{BotBackend, LoadError, RunOutcome, SkillError, SkillErrorKind, SkillLibrary, js_modules};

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
    Run { skill: String, args: Vec<serde_json::Value>, limit: Duration, reply: oneshot::Sender<RunOutcome> },
}

/// A handle to the engine thread; dropping it stops the thread once the current run ends.
pub struct Engine {
    jobs: mpsc::UnboundedSender<Job>,
    skill_names: Vec<String>,
}

impl Engine {
    /// Starts the engine thread, loads `library` into it and waits until it is ready.
    pub fn start(backend: Arc<dyn BotBackend>, library: SkillLibrary) -> Result<Engine, EngineError> {
        let (jobs, mut job_rx) = mpsc::unbounded_channel();
        let (ready_tx, ready_rx) = std::sync::mpsc::channel();
        let skill_names = library.names().map(str::to_string).collect();
        std::thread::Builder::new()
            .name("odyssey-js".into())
            .spawn(move || {
                let runtime = match tokio::runtime::Builder::new_current_thread().enable_all().build() {
                    Ok(runtime) => runtime,
                    Err(err) => return drop(ready_tx.send(Err(EngineError::Start(err.to_string())))),
                };
                runtime.block_on(async move {
                    let mut host = match SkillHost::new(backend, &library) {
                        Ok(host) => host,
                        Err(err) => return drop(ready_tx.send(Err(err))),
                    };
                    let _ = ready_tx.send(Ok(()));
                    while let Some(job) = job_rx.recv().await {
                        match job {
                            Job::Run { skill, args, limit, reply } => {
                                let _ = reply.send(host.run(&skill, args, limit).await);
                            }
                        }
                    }
                });
            })
            .map_err(|err| EngineError::Start(err.to_string()))?;
        ready_rx.recv().map_err(|_| EngineError::Stopped)??;
        Ok(Engine { jobs, skill_names })
    }

    /// Runs one skill with `args`, stopping it once `limit` has passed.
    pub async fn run(
        &self,
        skill: &str,
        args: Vec<serde_json::Value>,
        limit: Duration,
    ) -> Result<RunOutcome, EngineError> {
        let (reply, outcome) = oneshot::channel();
        self.jobs
            .send(Job::Run { skill: skill.to_string(), args, limit, reply })
            .map_err(|_| EngineError::Stopped)?;
        outcome.await.map_err(|_| EngineError::Stopped)
    }

    /// The names of the loaded skills, sorted.
    pub fn skill_names(&self) -> &[String] {
        &self.skill_names
    }
}

/// The JS runtime and what it has loaded; lives on the engine thread.
struct SkillHost {
    runtime: JsRuntime,
    backend: Arc<dyn BotBackend>,
    invoke: v8::Global<v8::Function>,
    /// Skill name -> the file it came from.
    skills: BTreeMap<String, PathBuf>,
}

impl SkillHost {
    fn new(backend: Arc<dyn BotBackend>, library: &SkillLibrary) -> Result<SkillHost, EngineError> {
        let mut extension = crate::ops::odyssey::init();
        extension.esm_files = Cow::Owned(js_modules::sources());
        extension.esm_entry_point = Some(js_modules::ENTRY_POINT);
        let op_backend = backend.clone();
        extension.op_state_fn = Some(Box::new(move |state| {
            state.put(Backend(op_backend));
            state.put(RunScope::default());
        }));
        let mut runtime = JsRuntime::try_new(RuntimeOptions { extensions: vec![extension], ..Default::default() })
            .map_err(|err| EngineError::Start(err.to_string()))?;
        let invoke = take_invoke_function(&mut runtime)?;
        let mut host = SkillHost { runtime, backend, invoke, skills: BTreeMap::new() };
        host.load(library)?;
        Ok(host)
    }

    /// Evaluates each skill file in the shared global scope, so skills call each other by name.
    fn load(&mut self, library: &SkillLibrary) -> Result<(), LoadError> {
        for file in &library.files {
            let script_name = file.path.display().to_string();
            self.runtime
                .execute_script(script_name, file.source.clone())
                .map_err(|err| script_error(&file.path, &err))?;
            if !self.global_is_function(&file.name) {
                return Err(LoadError::MissingFunction { path: file.path.clone(), name: file.name.clone() });
            }
            self.skills.insert(file.name.clone(), file.path.clone());
        }
        Ok(())
    }

    fn global_is_function(&mut self, name: &str) -> bool {
        deno_core::scope!(scope, &mut self.runtime);
        let global = scope.get_current_context().global(scope);
        let Some(key) = v8::String::new(scope, name) else { return false };
        global.get(scope, key.into()).is_some_and(|value| value.is_function())
    }

    async fn run(&mut self, skill: &str, args: Vec<serde_json::Value>, limit: Duration) -> RunOutcome {
        let started = Instant::now();
        let finish = |result: Result<serde_json::Value, SkillError>, chat: Vec<String>| {
            let (result, error) = match result {
                Ok(value) => (value, None),
                Err(err) => (serde_json::Value::Null, Some(err)),
            };
            RunOutcome { skill: skill.to_string(), success: error.is_none(), result, error, chat, elapsed: started.elapsed() }
        };
        if !self.skills.contains_key(skill) {
            return finish(Err(self.unknown_skill(skill)), Vec::new());
        }

        self.backend.discard_events();
        let cancel = CancellationToken::new();
        self.runtime.op_state().borrow_mut().put(RunScope { cancel: cancel.clone(), chat: Vec::new() });
        self.runtime.v8_isolate().cancel_terminate_execution();
        let watchdog = Watchdog::arm(self.runtime.v8_isolate().thread_safe_handle(), limit);

        let outcome = self.call_skill(skill, args, limit).await;

        let terminated = watchdog.disarm();
        cancel.cancel();
        // A terminated isolate stays terminated until told otherwise (QuickJS's flag is sticky).
        self.runtime.v8_isolate().cancel_terminate_execution();
        let result = match outcome {
            Some(result) if !terminated => result,
            _ => {
                self.backend.stop_actions();
                Err(SkillError::new(
                    SkillErrorKind::Timeout,
                    format!("{skill} did not finish within {:.1} s and was stopped", limit.as_secs_f64()),
                ))
            }
        };
        let chat = std::mem::take(&mut self.runtime.op_state().borrow_mut().borrow_mut::<RunScope>().chat);
        finish(result, chat)
    }

    /// Calls the skill and drives the event loop until it settles; `None` when `limit` passed.
    async fn call_skill(
        &mut self,
        skill: &str,
        args: Vec<serde_json::Value>,
        limit: Duration,
    ) -> Option<Result<serde_json::Value, SkillError>> {
        let call_args = {
            deno_core::scope!(scope, &mut self.runtime);
            let name = serde_v8::to_v8(scope, skill).expect("a string converts");
            let args = serde_v8::to_v8(scope, &args).expect("JSON converts");
            [v8::Global::new(scope, name), v8::Global::new(scope, args)]
        };
        let call = self.runtime.call_with_args(&self.invoke, &call_args);
        let settled = tokio::time::timeout(
            limit,
            self.runtime.with_event_loop_promise(Box::pin(call), PollEventLoopOptions::default()),
        )
        .await
        .ok()?;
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
                    format!("{skill} awaits a promise that nothing can settle (no bot action, timer or event is pending)"),
                ),
                other => SkillError::new(SkillErrorKind::Threw, other.to_string()),
            }),
        })
    }

    fn unknown_skill(&self, skill: &str) -> SkillError {
        let closest = closest_names(skill, self.skills.keys().map(String::as_str));
        let hint = if closest.is_empty() {
            format!("{} skills are loaded", self.skills.len())
        } else {
            format!("did you mean {}?", closest.join(", "))
        };
        SkillError::new(SkillErrorKind::UnknownSkill, format!("no skill named {skill}; {hint}"))
    }

    /// Places a thrown error at the innermost frame that lies in a skill file.
    fn skill_error(&self, js: &JsError) -> SkillError {
        let frame = js.frames.iter().find(|frame| {
            frame.file_name.as_deref().is_some_and(|file| self.skills.values().any(|path| path.as_os_str() == file))
        });
        SkillError {
            kind: SkillErrorKind::Threw,
            message: js.exception_message.trim_start_matches("Uncaught (in promise) ").trim_start_matches("Uncaught ").to_string(),
            file: frame.and_then(|frame| frame.file_name.clone()),
            line: frame.and_then(|frame| frame.line_number).map(|line| line as u32),
            column: frame.and_then(|frame| frame.column_number).map(|column| column as u32),
            stack: js.stack.clone(),
        }
    }
}

/// Takes the bootstrap's invoke function and removes it from the skills' global scope.
fn take_invoke_function(runtime: &mut JsRuntime) -> Result<v8::Global<v8::Function>, EngineError> {
    let invoke = runtime
        .execute_script("<odyssey>", "(() => { const f = globalThis.__odysseyInvoke; delete globalThis.__odysseyInvoke; return f; })()")
        .map_err(|err| EngineError::Start(err.to_string()))?;
    deno_core::scope!(scope, runtime);
    let local = v8::Local::new(scope, invoke);
    let function = v8::Local::<v8::Function>::try_from(local)
        .map_err(|_| EngineError::Start("the bootstrap defined no invoke function".into()))?;
    Ok(v8::Global::new(scope, function))
}

/// A syntax or top-level error while loading a skill file, placed at its line.
fn script_error(path: &std::path::Path, err: &JsError) -> LoadError {
    let file = path.display().to_string();
    let frame = err.frames.iter().find(|frame| frame.file_name.as_deref() == Some(file.as_str()));
    let (line, column) = match frame {
        Some(frame) => (frame.line_number.unwrap_or(0) as u32, frame.column_number.unwrap_or(0) as u32),
        None => location_in_stack(err.stack.as_deref().unwrap_or_default(), &file).unwrap_or((0, 0)),
    };
    LoadError::Script { path: path.to_path_buf(), line, column, message: err.exception_message.clone() }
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
/// deadline, which interrupts even `while (true) {}`.
struct Watchdog {
    disarm: std::sync::mpsc::Sender<()>,
    fired: Arc<AtomicBool>,
    thread: std::thread::JoinHandle<()>,
}

impl Watchdog {
    fn arm(isolate: v8::IsolateHandle, limit: Duration) -> Watchdog {
        let (disarm, disarmed) = std::sync::mpsc::channel::<()>();
        let fired = Arc::new(AtomicBool::new(false));
        let flag = fired.clone();
        let thread = std::thread::spawn(move || {
            if let Err(std::sync::mpsc::RecvTimeoutError::Timeout) = disarmed.recv_timeout(limit) {
                flag.store(true, Ordering::SeqCst);
                isolate.terminate_execution();
            }
        });
        Watchdog { disarm, fired, thread }
    }

    /// Stops the watchdog; true when it had already fired.
    fn disarm(self) -> bool {
        let _ = self.disarm.send(());
        let _ = self.thread.join();
        self.fired.load(Ordering::SeqCst)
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
