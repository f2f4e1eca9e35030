//! `odyssey run`'s command line: its flags, turned into the agent loop's options
//! ([`crate::play::RunOptions`]), and the summary printed with its exit code.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use crate::cli::args::{Connection, InspectArgs, LlmArgs, SkillDirs, duration, inspect_options};
use crate::commands::exec::ExecError;

/// `odyssey run`'s flags.
#[derive(clap::Args)]
pub struct RunArgs {
    /// What to achieve, in words ("obtain a diamond", "craft an iron sword").
    #[arg(long, required_unless_present = "explore", conflicts_with = "explore")]
    pub goal: Option<String>,
    /// Explore with no goal: each task is the next novel thing to learn.
    #[arg(long)]
    pub explore: bool,
    /// How the language model plans a goal: long-term (a whole plan) or dynamic (the
    /// next task each time).
    #[arg(long, value_enum, default_value = "long-term")]
    pub mode: crate::play::prompts::Mode,
    #[command(flatten)]
    pub llm: LlmArgs,
    /// Skills shortlisted for the actor.
    #[arg(long, default_value_t = 5)]
    pub top_k: usize,
    #[arg(long, default_value_t = 30)]
    pub max_iterations: usize,
    /// Game ticks the run may take (20 a second).
    #[arg(long)]
    pub max_ticks: Option<u64>,
    /// Seconds one task may run, prerequisites included.
    #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 900.0)]
    pub task_timeout: f64,
    /// Write a JSON line per iteration here; an existing file is added to (each run
    /// starts with a `start` line and ends with an `end` line).
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Replace the --trace file rather than add to it.
    #[arg(long, requires = "trace")]
    pub overwrite_trace: bool,
    /// Reconnection attempts after the server goes away, before the run ends.
    #[arg(long, default_value_t = 5)]
    pub reconnect_tries: u32,
    /// Seconds before the first reconnection attempt, doubled each time.
    #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 1.0)]
    pub reconnect_backoff: f64,
    /// The sentence-embedding model's folder (default: $ODYSSEY_EMBEDDING_MODEL, or the
    /// one scripts/setup installs); BM25 ranks skills when it is absent.
    #[arg(long)]
    pub embedding_model: Option<PathBuf>,
    #[command(flatten)]
    pub connection: Connection,
    #[command(flatten)]
    pub skills: SkillDirs,
    #[command(flatten)]
    pub inspect: InspectArgs,
}

impl RunArgs {
    /// Plays and prints the summary: exit 0 when the goal was met (or when exploring), 1 when
    /// not, 2 when the run could not be played, 130 after Ctrl-C.
    pub fn run(self, runtime: &tokio::runtime::Runtime) -> ExitCode {
        let Some(inspect) = inspect_options(self.inspect) else {
            return ExitCode::from(2);
        };
        let llm = match self.llm.client() {
            Ok(llm) => llm,
            Err(err) => {
                eprintln!("odyssey run: {err}");
                return ExitCode::from(2);
            }
        };
        let options = crate::play::RunOptions {
            mode: if self.goal.is_none() {
                crate::play::prompts::Mode::Explore
            } else {
                self.mode
            },
            goal: self.goal,
            llm,
            top_k: self.top_k,
            max_iterations: self.max_iterations,
            max_ticks: self.max_ticks,
            task_limit: Duration::from_secs_f64(self.task_timeout),
            trace: self.trace,
            overwrite_trace: self.overwrite_trace,
            reconnect_tries: self.reconnect_tries,
            reconnect_backoff: Duration::from_secs_f64(self.reconnect_backoff),
            world: self.connection.world(),
            auth: self.connection.auth(),
            server: self.connection.server,
            username: self.connection.username,
            skills_dirs: self.skills.dirs,
            embedding_model: self.embedding_model,
            inspect,
        };
        match runtime.block_on(crate::play::run(options)) {
            Ok(summary) => {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&summary).expect("the summary serialises")
                );
                if summary.goal_met || summary.goal.is_none() {
                    ExitCode::SUCCESS
                } else {
                    ExitCode::from(1)
                }
            }
            Err(err) => {
                eprintln!("odyssey run: {err}");
                match err {
                    // As a shell reports a command ended by SIGINT.
                    ExecError::Interrupted => ExitCode::from(130),
                    _ => ExitCode::from(2),
                }
            }
        }
    }
}
