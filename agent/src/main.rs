//! `odyssey`: plays Minecraft through a library of JavaScript skills.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use agent::exec::{ExecRequest, exec, parse_skill_arg};
use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "odyssey", version, about = "Plays Minecraft through a library of JavaScript skills")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one skill and print a JSON report (success, error, chat, inventory before and after).
    Exec {
        /// The skill's name, e.g. mineBlock.
        skill: String,
        /// The skill's arguments after `bot`: JSON values, or plain strings.
        args: Vec<String>,
        /// The server as HOST:PORT; without it the bundled test server is started.
        #[arg(long)]
        server: Option<String>,
        /// Offline-mode username.
        #[arg(long, default_value = "odyssey")]
        username: String,
        /// The skill folder.
        #[arg(long, default_value = default_skills_dir())]
        skills: PathBuf,
        /// Seconds the skill may run before it is stopped.
        #[arg(long, default_value_t = 120.0)]
        timeout: f64,
    },
    /// Print benchmark numbers: op round trips, engine and process start-up.
    Bench {
        /// How many `odyssey exec` processes to time against the bundled server (0 skips).
        #[arg(long, default_value_t = 3)]
        process_runs: usize,
    },
}

fn default_skills_dir() -> &'static str {
    concat!(env!("CARGO_MANIFEST_DIR"), "/../skills-js")
}

fn main() -> ExitCode {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "warn".into()),
        )
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    let runtime = tokio::runtime::Runtime::new().expect("tokio runtime");
    match cli.command {
        Command::Exec { skill, args, server, username, skills, timeout } => {
            let request = ExecRequest {
                skill,
                args: args.iter().map(|arg| parse_skill_arg(arg)).collect(),
                server,
                username,
                skills_dir: skills,
                time_limit: Duration::from_secs_f64(timeout),
            };
            match runtime.block_on(exec(request)) {
                Ok(report) => {
                    println!("{}", serde_json::to_string_pretty(&report).expect("report serialises"));
                    if report.outcome.success { ExitCode::SUCCESS } else { ExitCode::from(1) }
                }
                Err(err) => {
                    eprintln!("odyssey exec: {err}");
                    ExitCode::from(2)
                }
            }
        }
        Command::Bench { process_runs } => match runtime.block_on(agent::bench::run(process_runs)) {
            Ok(()) => ExitCode::SUCCESS,
            Err(err) => {
                eprintln!("odyssey bench: {err:#}");
                ExitCode::from(2)
            }
        },
    }
}
