//! The odyssey agent: the `odyssey` command line and what it drives.

pub mod actor;
pub mod benchmark;
pub mod bundled_server;
pub mod config;
pub mod critic;
pub mod embedding;
pub mod exec;
pub mod goal;
pub mod inspect;
pub mod inspector;
pub mod library;
pub mod llm;
pub mod logging;
pub mod observation;
pub mod perf;
pub mod planner;
pub mod progress;
pub mod prompts;
pub mod reload;
pub mod retrieval;
pub mod run;
pub mod serve;
pub mod trace;

/// Where Microsoft accounts' tokens are cached: the user's cache folder
/// (`~/.cache/odyssey/microsoft-accounts.json` on Linux), private to its owner.
pub fn accounts_cache() -> std::path::PathBuf {
    dirs::cache_dir()
        .unwrap_or_else(std::env::temp_dir)
        .join("odyssey")
        .join("microsoft-accounts.json")
}
