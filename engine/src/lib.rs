//! The JavaScript host: a deno_core runtime on its own thread that loads Mineflayer-style
//! skill files and runs them against a [`BotBackend`], with a time limit and cancellation.

mod backend;
pub mod fake_backend;
mod js_modules;
mod ops;
mod outcome;
mod runtime;
mod skills;

pub use backend::BotBackend;
pub use outcome::{RunOutcome, SkillError, SkillErrorKind};
pub use runtime::{Engine, EngineError};
pub use skills::{LoadError, SkillFile, SkillLibrary};
