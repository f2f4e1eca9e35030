//! Hot reload: the skill folders read and checked again, and the result swapped into the
//! running engine, or rejected with every problem while the last good library stays active.
//! Triggered by file changes (`watch`), SIGHUP, an operator's chat command or stdin.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use engine::{Engine, LoadError, SkillLibrary};
use notify_debouncer_full::notify::RecursiveMode;
use notify_debouncer_full::{DebounceEventResult, Debouncer, RecommendedCache, new_debouncer};
use serde::Serialize;

/// How long the watcher waits for a burst of writes (an editor's save) to end.
pub const DEBOUNCE: Duration = Duration::from_millis(30);

#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "event", rename_all = "snake_case")]
pub enum ReloadOutcome {
    /// The new library is active.
    Reloaded { cause: String, skills: usize, changed: Vec<String>, seconds: f64 },
    /// Nothing any skill runs changed.
    Unchanged { cause: String },
    /// The new library was refused; the old one stays active.
    ReloadRejected { cause: String, problems: Vec<String> },
}

pub struct Reloader {
    engine: Arc<Engine>,
    dirs: Vec<PathBuf>,
}

impl Reloader {
    pub fn new(engine: Arc<Engine>, dirs: Vec<PathBuf>) -> Reloader {
        Reloader { engine, dirs }
    }

    /// Reads the folders again and swaps the library in when it checks clean.
    pub async fn reload(&self, cause: &str) -> ReloadOutcome {
        let started = Instant::now();
        let cause = cause.to_string();
        let library = match SkillLibrary::load(&self.dirs) {
            Ok(library) => library,
            Err(LoadError::Problems(problems)) => {
                return ReloadOutcome::ReloadRejected { cause, problems: problems.iter().map(ToString::to_string).collect() };
            }
            Err(err) => return ReloadOutcome::ReloadRejected { cause, problems: vec![err.to_string()] },
        };
        let skills = library.graph.library.skills.len();
        match self.engine.swap(library).await {
            Ok(changed) if changed.is_empty() => ReloadOutcome::Unchanged { cause },
            Ok(changed) => ReloadOutcome::Reloaded { cause, skills, changed, seconds: started.elapsed().as_secs_f64() },
            Err(err) => ReloadOutcome::ReloadRejected { cause, problems: vec![err.to_string()] },
        }
    }
}

/// Calls `on_change` after each burst of changes to `*.js` files (or `description/*.txt`) in
/// the folders: edits, new files, deletions and renames.
pub fn watch(
    dirs: &[PathBuf],
    on_change: impl Fn() + Send + 'static,
) -> Result<Debouncer<notify_debouncer_full::notify::RecommendedWatcher, RecommendedCache>, String> {
    let mut debouncer = new_debouncer(DEBOUNCE, None, move |result: DebounceEventResult| {
        let relevant = match result {
            Ok(events) => events.iter().flat_map(|event| event.paths.iter()).any(|path| {
                path.extension().is_some_and(|ext| ext == "js" || ext == "txt")
            }),
            Err(errors) => {
                for error in errors {
                    tracing::warn!("watching the skill folders: {error}");
                }
                false
            }
        };
        if relevant {
            on_change();
        }
    })
    .map_err(|err| format!("cannot watch the skill folders: {err}"))?;
    for dir in dirs {
        debouncer
            .watch(dir, RecursiveMode::Recursive)
            .map_err(|err| format!("cannot watch {}: {err}", dir.display()))?;
    }
    Ok(debouncer)
}
