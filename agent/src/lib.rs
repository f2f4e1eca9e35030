//! The odyssey agent: the `odyssey` command line and what it drives.

pub mod actor;
pub mod perf;
pub mod benchmark;
pub mod bundled_server;
pub mod critic;
pub mod embedding;
pub mod exec;
pub mod goal;
pub mod inspect;
pub mod inspector;
pub mod library;
pub mod llm;
pub mod observation;
pub mod planner;
pub mod prompts;
pub mod reload;
pub mod retrieval;
pub mod run;
pub mod serve;
pub mod trace;

/// The bundled skill library of this source tree.
pub const DEFAULT_SKILLS_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../skills-js");
