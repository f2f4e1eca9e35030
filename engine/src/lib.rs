//! The JavaScript host: a deno_core runtime on its own thread that loads Mineflayer-style
//! skill files and runs them against a [`BotBackend`], with a time limit and cancellation.

#[cfg(all(feature = "quickjs", feature = "v8"))]
compile_error!(
    "choose one JavaScript backend: QuickJS (default) or V8 (--no-default-features --features v8)"
);
#[cfg(not(any(feature = "quickjs", feature = "v8")))]
compile_error!("a JavaScript backend is needed: the `quickjs` (default) or `v8` feature");

mod events;
pub mod fake_backend;
mod js_modules;
mod limits;
pub mod ops;
mod outcome;
mod registry;
mod resolve;
mod runtime;
mod skills;

pub use events::EngineEvent;
pub use limits::{DEFAULT_MEMORY_MIB, Limits};
pub use ops::BotBackend;
pub use outcome::{RunOutcome, SkillError, SkillErrorKind};
pub use resolve::ResolvedRun;
pub use runtime::{Engine, EngineError};
pub use skills::{LoadError, SkillLibrary};
