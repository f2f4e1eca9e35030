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

/// The folder of the running binary: where odyssey looks, at run time, for what a checkout
/// holds beside it (the test server, the embedding model, git's commit), no path of the build
/// machine being compiled in.
pub fn exe_dir() -> Option<std::path::PathBuf> {
    std::env::current_exe()
        .ok()?
        .parent()
        .map(std::path::Path::to_path_buf)
}

/// Where Microsoft accounts' tokens are cached: the user's cache folder
/// (`~/.cache/odyssey/microsoft-accounts.json` on Linux), private to its owner.
pub fn accounts_cache() -> std::path::PathBuf {
    dirs::cache_dir()
        .unwrap_or_else(std::env::temp_dir)
        .join("odyssey")
        .join("microsoft-accounts.json")
}
