//! The odyssey agent: the `odyssey` command line and what it drives.

pub mod bench;
pub mod bundled_server;
pub mod exec;
pub mod inspect;
pub mod llm;
pub mod programmatic;
pub mod reload;
pub mod retrieval;
pub mod serve;

/// The bundled skill library of this source tree.
pub const DEFAULT_SKILLS_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../skills-js");
