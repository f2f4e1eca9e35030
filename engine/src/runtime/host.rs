//! The engine thread's side: the JavaScript runtime with the bootstrap's `bot`, the skill
//! library it evaluated (swapped file by file on reload), and one skill run at a time under
//! the watchdog.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use deno_core::error::{CoreErrorKind, JsError};
use deno_core::{JsRuntime, PollEventLoopOptions, RuntimeOptions, serde_v8, v8};
use tokio_util::sync::CancellationToken;

use super::deferred::{self, Deferred, LoadedLibrary};
use super::watchdog::{Alarm, Watchdog};
use super::{CurrentRun, EngineError};
use crate::ops::{OpBot, RunScope};
use crate::{
    BotBackend, Limits, LoadError, RunOutcome, SkillError, SkillErrorKind, SkillLibrary, js_modules,
};

/// The JS runtime and what it has loaded; lives on the engine thread.
pub(super) struct SkillHost {
    runtime: JsRuntime,
    backend: Arc<dyn BotBackend>,
    invoke: v8::Global<v8::Function>,
    /// The library evaluated: its files and sources (a swap evaluates only what changed), the
    /// file each skill comes from, and the problems that say why a skill asked for is missing.
    library: SkillLibrary,
    current: CurrentRun,
    limits: Limits,
}

impl SkillHost {
    /// The library evaluated now.
    pub(super) fn library(&self) -> &SkillLibrary {
        &self.library
    }

    /// The heap's bytes once its garbage is collected.
    pub(super) fn heap_used(&mut self) -> usize {
        let isolate = self.runtime.v8_isolate();
        isolate.low_memory_notification();
        isolate.get_heap_statistics().used_heap_size()
    }

    /// The host with `library` loaded, and the members of its bot.
    pub(super) fn new(
        backend: Arc<dyn BotBackend>,
        library: &SkillLibrary,
        current: CurrentRun,
        limits: Limits,
    ) -> Result<(SkillHost, graph::BotApi), EngineError> {
        let mut extension = crate::ops::odyssey::init();
        extension.esm_files = Cow::Owned(js_modules::sources());
        extension.esm_entry_point = Some(js_modules::ENTRY_POINT);
        let op_backend = backend.clone();
        extension.op_state_fn = Some(Box::new(move |state| {
            state.put(OpBot(op_backend));
            state.put(RunScope::default());
            state.put(LoadedLibrary(SkillLibrary::empty().graph));
            state.put(Deferred::default());
        }));
        let mut runtime = JsRuntime::try_new(RuntimeOptions {
            extensions: vec![extension],
            create_params: Some(v8::CreateParams::default().heap_limits(0, limits.memory)),
            ..Default::default()
        })
        .map_err(|err| EngineError::Start(err.to_string()))?;
        let invoke = take_function(&mut runtime, "__odysseyInvoke")?;
        let bot_api = take_bot_api(&mut runtime)?;
        let mut host = SkillHost {
            runtime,
            backend,
            invoke,
            library: SkillLibrary::empty(),
            current,
            limits,
        };
        host.swap(library)?;
        Ok((host, bot_api))
    }

    /// Evaluates the files of `library` that are new or changed, in the shared global scope so
    /// skills call each other by name, and forgets skills it no longer has. Everything else in
    /// the global scope, and the bot, stay as they are.
    pub(super) fn swap(&mut self, library: &SkillLibrary) -> Result<Vec<String>, LoadError> {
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
        // winner's definition is the one left in the global scope; or, where it only declares
        // its own functions, deferred to its first use.
        let declared_by = deferred::declared_by(files);
        let changed: Vec<&graph::SourceFile> = files
            .iter()
            .filter(|file| {
                file.functions
                    .iter()
                    .any(|name| changed_skills.contains(name))
            })
            .collect();
        let (to_defer, to_evaluate): (Vec<&graph::SourceFile>, Vec<&graph::SourceFile>) = changed
            .into_iter()
            .partition(|file| deferred::deferrable(file, &declared_by));
        // Declarations are hoisted, so a file that throws half-way has already replaced its
        // functions: keep the old ones to put back. (Reading a deferred one evaluates the old
        // version of its file: the library in the op state is still the old one here.)
        let replaced: Vec<(String, Option<v8::Global<v8::Value>>)> = to_evaluate
            .iter()
            .flat_map(|file| file.functions.iter())
            .map(|name| (name.clone(), self.global(name)))
            .collect();
        self.set_loaded(library.graph.clone());
        let mut evaluated = to_evaluate;
        for file in to_defer {
            if !self.defer(file) {
                evaluated.push(file);
            }
        }
        if let Err(err) = self.evaluate(&evaluated) {
            for (name, old) in replaced {
                self.set_global(&name, old);
            }
            self.set_loaded(self.library.graph.clone());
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
        // A deferred file attaches its skills' metadata when it is evaluated.
        for skill in library.graph.library.skills.values() {
            if !self.deferred(&skill.name) {
                self.attach_meta(&skill.name, &skill.meta);
            }
        }
        self.library = library.clone();
        Ok(changed_skills.into_iter().collect())
    }

    /// Which library a deferred file's first use evaluates from.
    fn set_loaded(&mut self, graph: Arc<graph::SkillGraph>) {
        self.runtime
            .op_state()
            .borrow_mut()
            .put(LoadedLibrary(graph));
    }

    /// Makes `file`'s functions evaluate it on first use; false when one of its names is
    /// already a function an evaluated script declared (which stays put).
    fn defer(&mut self, file: &graph::SourceFile) -> bool {
        deno_core::scope!(scope, &mut self.runtime);
        deferred::defer(scope, file)
    }

    /// Whether `name` is a deferred file's function not yet evaluated.
    fn deferred(&mut self, name: &str) -> bool {
        deno_core::scope!(scope, &mut self.runtime);
        deferred::is_deferred(scope, name)
    }

    /// Runs each file's top-level code, under the watchdog: a file that spins there would
    /// otherwise hold the engine thread, and with it `quit` and every reload, for ever.
    fn evaluate(&mut self, files: &[&graph::SourceFile]) -> Result<(), LoadError> {
        for file in files {
            {
                // Its declarations replace what waited under its names.
                deno_core::scope!(scope, &mut self.runtime);
                for name in &file.functions {
                    deferred::forget(scope, name);
                }
            }
            self.runtime.v8_isolate().cancel_terminate_execution();
            let watchdog = Watchdog::arm(
                self.runtime.v8_isolate().thread_safe_handle(),
                self.limits.load_time,
            );
            let evaluated = self
                .runtime
                .execute_script(deferred::script_name(&file.path), file.source.clone());
            let out_of_memory = self.runtime.v8_isolate().is_execution_terminating();
            let fired = watchdog.disarm();
            self.runtime.v8_isolate().cancel_terminate_execution();
            match (evaluated, fired) {
                (_, Some(_)) => return Err(self.spun_at_load(file)),
                (_, None) if out_of_memory => {
                    let (line, column) = file.runs_at_load.unwrap_or((1, 1));
                    return Err(LoadError::Script {
                        path: file.path.clone(),
                        line,
                        column,
                        message: format!(
                            "its top-level code ran out of memory (the engine's heap holds {} MiB)",
                            self.limits.memory / (1024 * 1024)
                        ),
                    });
                }
                (Err(err), None) => return Err(script_error(&file.path, &err)),
                (Ok(_), None) => {}
            }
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

    /// The error for a file whose top-level code ran past the load limit. QuickJS's stop
    /// carries no frame, so the line is the file's first top-level statement that is not a
    /// declaration: what runs at load.
    fn spun_at_load(&self, file: &graph::SourceFile) -> LoadError {
        let (line, column) = file.runs_at_load.unwrap_or((1, 1));
        LoadError::Script {
            path: file.path.clone(),
            line,
            column,
            message: format!(
                "its top-level code did not finish within {:.1} s and was stopped (code outside functions runs when the file loads; move the work into a skill)",
                self.limits.load_time.as_secs_f64()
            ),
        }
    }

    /// A run that ran out of memory and left the heap too full for the next one.
    pub(super) fn starved(&mut self, outcome: &RunOutcome) -> bool {
        if outcome.error.as_ref().map(|err| &err.kind) != Some(&SkillErrorKind::OutOfMemory) {
            return false;
        }
        let isolate = self.runtime.v8_isolate();
        isolate.low_memory_notification();
        let used = isolate.get_heap_statistics().used_heap_size();
        self.limits.exhausted(used)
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
        // A name still waiting for its file is a lazy property, which a write does not replace.
        if deferred::is_deferred(scope, name) {
            deferred::forget(scope, name);
            global.delete(scope, key.into());
        }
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

    pub(super) async fn run(
        &mut self,
        skill: &str,
        args: Vec<serde_json::Value>,
        limit: Duration,
        taken: tokio::sync::oneshot::Sender<()>,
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
        let _ = taken.send(());

        let acting = Acting::start(self.backend.clone());
        let outcome = self.call_skill(skill, args, limit, &stopper.stopped).await;
        drop(acting);

        // Only the watchdog and the heap limit terminate the isolate; QuickJS's heap limit
        // terminates rather than throw, since the error could not be built without memory.
        let terminated = self.runtime.v8_isolate().is_execution_terminating();
        self.current.lock().take();
        let fired = watchdog.disarm();
        cancel.cancel();
        // A terminated isolate stays terminated until told otherwise (QuickJS's flag is sticky).
        self.runtime.v8_isolate().cancel_terminate_execution();
        let result = match (outcome, fired) {
            (_, None) if terminated => {
                self.backend.stop_actions();
                Err(SkillError {
                    file: self
                        .library
                        .graph
                        .skill(skill)
                        .map(|found| found.file.display().to_string()),
                    ..SkillError::new(
                        SkillErrorKind::OutOfMemory,
                        format!(
                            "{skill} ran out of memory: the engine's heap holds {} MiB (--skill-memory)",
                            self.limits.memory / (1024 * 1024)
                        ),
                    )
                })
            }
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
            kind: error_kind(&js.exception_message),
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

/// What kind of failure a thrown error is: the engine's limits throw errors of their own.
fn error_kind(message: &str) -> SkillErrorKind {
    if message.contains("out of memory") {
        SkillErrorKind::OutOfMemory
    } else if message.contains("Maximum call stack size exceeded") {
        SkillErrorKind::StackOverflow
    } else {
        SkillErrorKind::Threw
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

/// One of the bootstrap's functions for the engine.
fn take_function(
    runtime: &mut JsRuntime,
    name: &str,
) -> Result<v8::Global<v8::Function>, EngineError> {
    let value = take_global(runtime, name)?;
    deno_core::scope!(scope, runtime);
    let local = v8::Local::new(scope, value);
    let function = v8::Local::<v8::Function>::try_from(local)
        .map_err(|_| EngineError::Start(format!("the bootstrap defined no {name} function")))?;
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

/// A skill running on the bot, for as long as it lives: the bot hears when it starts and, however
/// the run ends, when it stops.
struct Acting(Arc<dyn BotBackend>);

impl Acting {
    fn start(backend: Arc<dyn BotBackend>) -> Acting {
        backend.acting(true);
        Acting(backend)
    }
}

impl Drop for Acting {
    fn drop(&mut self) {
        self.0.acting(false);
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
