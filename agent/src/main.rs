//! `odyssey`: plays Minecraft through a library of JavaScript skills.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use agent::bundled_server::World;
use agent::exec::{ExecRequest, exec, parse_skill_arg};
use agent::progress::Progress;
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "odyssey",
    about = "Plays Minecraft through a library of JavaScript skills"
)]
struct Cli {
    /// A config file (TOML) whose values stand in for flags not given; without it, $ODYSSEY_CONFIG
    /// or ./odyssey.toml when there is one. `odyssey config` shows what each key comes to.
    // Read before the rest of the command line, by `agent::config::ConfigFile::find`.
    #[arg(long = "config", global = true, value_name = "FILE")]
    _config: Option<PathBuf>,
    /// Say more on stderr: odyssey's debug events and its dependencies' info (twice: trace and
    /// debug). RUST_LOG, when set, says exactly what to show instead.
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    verbose: u8,
    /// Say less on stderr: only warnings (twice: only errors).
    #[arg(short, long, global = true, action = clap::ArgAction::Count, conflicts_with = "verbose")]
    quiet: u8,
    /// How stderr's log lines are written: text for a person, json for a log collector.
    #[arg(long, global = true, value_enum, default_value = "text")]
    log_format: agent::logging::LogFormat,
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
        #[command(flatten)]
        connection: Connection,
        #[command(flatten)]
        skills: SkillDirs,
        /// Seconds the skill may run before it is stopped, prerequisites included.
        #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 120.0)]
        timeout: f64,
        /// Run only the skill, without first running its unmet prerequisites.
        #[arg(long)]
        no_prerequisites: bool,
        #[command(flatten)]
        inspect: InspectArgs,
        /// Stay connected and run the skill again each time the skill folders change and
        /// reload cleanly, printing `odyssey serve`'s JSON lines; ends when stdin closes.
        #[arg(long, conflicts_with = "no_prerequisites")]
        watch: bool,
    },
    /// Connect one bot and run skills as requested on stdin (`run SKILL [ARGS...]`, `reload`,
    /// `quit`) or in chat by an operator (`odyssey run ...`), printing JSON lines.
    Serve {
        #[command(flatten)]
        connection: Connection,
        #[command(flatten)]
        skills: SkillDirs,
        /// Reload the skills when their files change (SIGHUP and `reload` always do).
        #[arg(long)]
        watch: bool,
        /// A player whose chat requests the bot obeys; repeat for several.
        #[arg(long = "operator")]
        operators: Vec<String>,
        /// Seconds one request may run, prerequisites included.
        #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 600.0)]
        timeout: f64,
        #[command(flatten)]
        inspect: InspectArgs,
    },
    /// Play towards a goal, or explore, as the agent: the planner chooses tasks, the actor a
    /// skill for each, the critic judges; with no --llm-url the embedded planner maps the
    /// goal's item to its skill through the graph. Prints a JSON summary.
    Run {
        /// What to achieve, in words ("obtain a diamond", "craft an iron sword").
        #[arg(long, required_unless_present = "explore", conflicts_with = "explore")]
        goal: Option<String>,
        /// Explore with no goal: each task is the next novel thing to learn.
        #[arg(long)]
        explore: bool,
        /// How the language model plans a goal: long-term (a whole plan) or dynamic (the
        /// next task each time).
        #[arg(long, value_enum, default_value = "long-term")]
        mode: agent::prompts::Mode,
        #[command(flatten)]
        llm: LlmArgs,
        /// Skills shortlisted for the actor.
        #[arg(long, default_value_t = 5)]
        top_k: usize,
        #[arg(long, default_value_t = 30)]
        max_iterations: usize,
        /// Game ticks the run may take (20 a second).
        #[arg(long)]
        max_ticks: Option<u64>,
        /// Seconds one task may run, prerequisites included.
        #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 900.0)]
        task_timeout: f64,
        /// Write a JSON line per iteration here.
        #[arg(long)]
        trace: Option<PathBuf>,
        /// Reconnection attempts after the server goes away, before the run ends.
        #[arg(long, default_value_t = 5)]
        reconnect_tries: u32,
        /// Seconds before the first reconnection attempt, doubled each time.
        #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 1.0)]
        reconnect_backoff: f64,
        /// The sentence-embedding model's folder (default: $ODYSSEY_EMBEDDING_MODEL, or the
        /// one scripts/setup installs); BM25 ranks skills when it is absent.
        #[arg(long)]
        embedding_model: Option<PathBuf>,
        #[command(flatten)]
        connection: Connection,
        #[command(flatten)]
        skills: SkillDirs,
        #[command(flatten)]
        inspect: InspectArgs,
    },
    /// List or inspect the skill library.
    Skills {
        #[command(subcommand)]
        command: SkillsCommand,
    },
    /// Check the skill library: every file parses, every required or called skill exists, no
    /// cycles; notes where declared requirements and the calls in bodies disagree.
    Check {
        #[command(flatten)]
        skills: SkillDirs,
    },
    /// Print the dependency graph, of the whole library or of one skill's prerequisites.
    Graph {
        /// Only this skill's closure.
        skill: Option<String>,
        /// tree, dot, mermaid or json.
        #[arg(long, default_value = "tree", value_parser = agent::inspect::parse_format)]
        format: graph::ExportFormat,
        /// What depends on the skill, instead of what it depends on.
        #[arg(long)]
        reverse: bool,
        #[command(flatten)]
        skills: SkillDirs,
    },
    /// Print the steps that would run for a skill, given an inventory, without running them.
    Plan {
        skill: String,
        /// A JSON inventory: {"stone_pickaxe": 1} or a list of {"name", "count"}; empty if absent.
        #[arg(long, conflicts_with = "server")]
        inventory: Option<PathBuf>,
        /// Read the inventory of a bot connected to HOST:PORT instead.
        #[arg(long)]
        server: Option<String>,
        /// Offline-mode username for --server.
        #[arg(long, default_value = "odyssey")]
        username: String,
        /// Print the plan as JSON.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        skills: SkillDirs,
    },
    /// Print the effective configuration, key by key, with where each value came from (an
    /// environment variable, the config file and its line, or odyssey's default); secrets masked.
    Config,
    /// Print benchmark numbers: op round trips, engine and process start-up; `bench tasks`,
    /// `bench farming` and `bench explore` run the paper's agent benchmark.
    Bench {
        /// How many `odyssey exec` processes to time against the bundled server (0 skips).
        #[arg(long, default_value_t = 3)]
        process_runs: usize,
        #[command(subcommand)]
        suite: Option<BenchSuite>,
    },
}

#[derive(Subcommand)]
enum BenchSuite {
    /// The paper's five programmatic tasks (crafting table, wooden, stone and iron tool,
    /// diamond), each from an empty inventory on fresh generated worlds, through the agent:
    /// time and success rate within 2, 5, 10 and 15 minutes, as Table 1 shows them.
    Tasks {
        /// Only these tasks (crafting-table, wooden-tool, stone-tool, iron-tool, diamond); all by default.
        #[arg(long, value_delimiter = ',', value_parser = parse_task)]
        tasks: Vec<agent::benchmark::programmatic::Task>,
        /// Minutes of game time before a run counts as failed.
        #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 15.0)]
        limit_minutes: f64,
        #[command(flatten)]
        common: BenchArgs,
    },
    /// The dynamic-immediate planning tasks (collect seeds, hoe farmland, shear sheep, milk
    /// cow, cook meat, obtain leather, make sugar, collect water): success, time and LLM calls.
    Farming {
        /// Only these tasks (collect-seeds, hoe-farmland, shear-sheep, milk-cow, cook-meat,
        /// obtain-leather, make-sugar, collect-water); all by default.
        #[arg(long, value_delimiter = ',', value_parser = parse_farming_task)]
        tasks: Vec<agent::benchmark::farming::Task>,
        /// Minutes of game time before a run counts as failed (the paper: 30).
        #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 30.0)]
        limit_minutes: f64,
        #[command(flatten)]
        common: BenchArgs,
    },
    /// The long-term planning tasks: prepare, then fight summoned monsters in an arena
    /// (1 zombie, 1 skeleton, 1 spider, ..., 3 zombie): success, health left, time, LLM calls.
    Combat {
        /// Only these tasks (1-zombie, 1-skeleton, 1-spider, 1-zombified_piglin,
        /// 1-zombie+1-skeleton, 1-zombie+1-spider, 1-zombie+1-skeleton+1-spider, 3-zombie).
        #[arg(long, value_delimiter = ',', value_parser = parse_combat_task)]
        tasks: Vec<agent::benchmark::combat::Task>,
        /// Rounds per run: 1 is single-round; more plan again after a lost round (the paper: 3).
        #[arg(long, default_value_t = 1)]
        rounds: usize,
        /// Minutes of game time the preparation may take (the paper: 20, 24000 ticks).
        #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 20.0)]
        limit_minutes: f64,
        #[command(flatten)]
        common: BenchArgs,
    },
    /// Autonomous exploration: distinct items, items crafted and distance after each
    /// iteration, with an SVG plot of the curves.
    Explore {
        #[arg(long, default_value_t = 160)]
        iterations: usize,
        /// Minutes one task may run.
        #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 5.0)]
        task_minutes: f64,
        /// Draw the curves into this SVG file.
        #[arg(long)]
        plot: Option<PathBuf>,
        #[command(flatten)]
        common: BenchArgs,
    },
}

/// What every benchmark suite takes.
#[derive(clap::Args)]
struct BenchArgs {
    /// Runs per task; run i plays on the generated world of seed FIRST_SEED + i.
    #[arg(long, default_value_t = 5)]
    runs: usize,
    #[arg(long, default_value_t = 1)]
    first_seed: i64,
    /// A 26.1 server where the bot is op, instead of a bundled test server per run (each run
    /// then starts with respawnAndClear).
    #[arg(long)]
    server: Option<String>,
    /// Also write the results as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
    #[command(flatten)]
    llm: LlmArgs,
    #[arg(long)]
    embedding_model: Option<PathBuf>,
    #[command(flatten)]
    skills: SkillDirs,
}

impl BenchArgs {
    /// The suite's options: the tasks asked for, or all of them.
    fn options<T: Clone>(
        &self,
        tasks: Vec<T>,
        all: &[T],
        limit_minutes: f64,
    ) -> Result<agent::benchmark::Options<T>, agent::llm::LlmError> {
        Ok(agent::benchmark::Options {
            tasks: if tasks.is_empty() {
                all.to_vec()
            } else {
                tasks
            },
            runs: self.runs.max(1),
            first_seed: self.first_seed,
            limit: Duration::from_secs_f64(limit_minutes * 60.0),
            setup: self.setup()?,
        })
    }

    fn setup(&self) -> Result<agent::benchmark::Setup, agent::llm::LlmError> {
        Ok(agent::benchmark::Setup {
            server: self.server.clone(),
            llm: self.llm.config()?,
            skills_dirs: self.skills.dirs.clone(),
            embedding_model: self.embedding_model.clone(),
        })
    }
}

fn parse_task(name: &str) -> Result<agent::benchmark::programmatic::Task, String> {
    agent::benchmark::programmatic::task_named(name).ok_or_else(|| {
        format!("no task {name}: crafting-table, wooden-tool, stone-tool, iron-tool or diamond")
    })
}

fn parse_combat_task(name: &str) -> Result<agent::benchmark::combat::Task, String> {
    let names: Vec<String> = agent::benchmark::combat::TASKS
        .iter()
        .map(|task| task.name.replace(", ", "+").replace(' ', "-"))
        .collect();
    agent::benchmark::combat::task_named(name)
        .ok_or_else(|| format!("no task {name}: {}", names.join(", ")))
}

fn parse_farming_task(name: &str) -> Result<agent::benchmark::farming::Task, String> {
    let names: Vec<String> = agent::benchmark::farming::TASKS
        .iter()
        .map(|task| task.name.replace(' ', "-"))
        .collect();
    agent::benchmark::farming::task_named(name)
        .ok_or_else(|| format!("no task {name}: {}", names.join(", ")))
}

#[derive(Subcommand)]
enum SkillsCommand {
    /// Every skill with its category, format and description.
    List {
        #[command(flatten)]
        skills: SkillDirs,
    },
    /// The skills that best serve a subgoal in words ("get some wood"), ranked with scores
    /// (sentence embeddings of the descriptions when the model is installed, BM25 otherwise).
    Search {
        query: String,
        /// How many to show.
        #[arg(long, default_value_t = 5)]
        top: usize,
        /// Rank by BM25 even when the embedding model is installed.
        #[arg(long)]
        bm25: bool,
        /// The embedding model's folder, as for `run`.
        #[arg(long)]
        embedding_model: Option<PathBuf>,
        #[command(flatten)]
        skills: SkillDirs,
    },
    /// Write the library built into the binary to DIR as files to edit, then load them with
    /// `--skills DIR` (hot reload watches them under `serve --watch` and `exec --watch`).
    Export {
        dir: PathBuf,
        /// Overwrite files of the same names already in DIR.
        #[arg(long)]
        force: bool,
    },
}

/// The language model, when there is one.
#[derive(clap::Args)]
struct LlmArgs {
    /// An OpenAI-compatible endpoint up to and including /v1 (Ollama:
    /// http://127.0.0.1:11434/v1); without it the embedded planner runs.
    #[arg(long)]
    llm_url: Option<String>,
    /// The model's name at the endpoint.
    #[arg(long, default_value = "qwen2.5:14b")]
    model: String,
    /// The environment variable holding the API key, if the endpoint wants one.
    #[arg(long)]
    api_key_env: Option<String>,
    /// Seconds one answer may take.
    #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 120.0)]
    llm_timeout: f64,
    /// Tries after the first for an answer that timed out or failed with 5xx/429.
    #[arg(long, default_value_t = 3)]
    llm_retries: u32,
}

impl LlmArgs {
    fn config(&self) -> Result<Option<agent::llm::LlmConfig>, agent::llm::LlmError> {
        let Some(url) = &self.llm_url else {
            return Ok(None);
        };
        let mut config = agent::llm::LlmConfig::new(url, &self.model, self.api_key_env.as_deref())?;
        config.timeout = Duration::from_secs_f64(self.llm_timeout);
        config.retries = self.llm_retries;
        Ok(Some(config))
    }
}

/// Where the bot plays.
#[derive(clap::Args)]
struct Connection {
    /// The server as HOST:PORT; without it the bundled test server is started.
    #[arg(long)]
    server: Option<String>,
    /// The account: an offline-mode username, or with --auth microsoft the Microsoft account's
    /// e-mail.
    #[arg(
        long = "account",
        visible_alias = "username",
        value_name = "NAME",
        default_value = "odyssey"
    )]
    username: String,
    /// offline for servers in offline mode; microsoft to sign in (a device code, printed on
    /// stderr, the first time; the tokens are then cached in the user's cache folder).
    #[arg(long, default_value = "offline", value_parser = ["offline", "microsoft"])]
    auth: String,
    /// The bundled server's world: flat, or generated from --seed.
    #[arg(long, default_value = "flat", value_parser = ["flat", "generated"])]
    world: String,
    /// The generated world's seed.
    #[arg(long, default_value_t = 1)]
    seed: i64,
}

impl Connection {
    fn world(&self) -> World {
        if self.world == "generated" {
            World::Generated { seed: self.seed }
        } else {
            World::Flat
        }
    }

    fn auth(&self) -> protocol::Auth {
        match self.auth.as_str() {
            "microsoft" => protocol::Auth::Microsoft {
                cache_file: agent::accounts_cache(),
            },
            _ => protocol::Auth::Offline,
        }
    }

    fn serve_options(self, skills: SkillDirs, timeout: f64) -> agent::serve::ServeOptions {
        agent::serve::ServeOptions {
            world: self.world(),
            auth: self.auth(),
            server: self.server,
            username: self.username,
            skills_dirs: skills.dirs,
            watch: false,
            operators: Vec::new(),
            time_limit: Duration::from_secs_f64(timeout),
            rerun: None,
            inspect: None,
        }
    }
}

/// Live inspection of the bot from a browser or a WebSocket client.
#[derive(clap::Args)]
struct InspectArgs {
    /// Serve a web page and a WebSocket of events and commands at HOST:PORT (see
    /// docs/inspect-protocol.md); loopback only, unless a token is given.
    #[arg(long, value_name = "HOST:PORT")]
    inspect: Option<std::net::SocketAddr>,
    /// The token viewers must give as ?token=...; needed to bind beyond loopback.
    #[arg(long, requires = "inspect")]
    inspect_token: Option<String>,
}

impl InspectArgs {
    fn options(self) -> Result<Option<agent::inspector::InspectOptions>, String> {
        self.inspect
            .map(|address| agent::inspector::InspectOptions::new(address, self.inspect_token))
            .transpose()
    }
}

#[derive(clap::Args)]
struct SkillDirs {
    /// A skill folder, in odyssey's or Voyager's format, in place of the library built into the
    /// binary; repeat it to load several side by side, and name `builtin` among them to keep
    /// the built-in library too (`--skills builtin --skills ./mine`).
    #[arg(long = "skills", default_value = "builtin", value_parser = skill_dir)]
    dirs: Vec<PathBuf>,
}

/// A `--skills` value: a folder, or `builtin` for the library inside the binary.
fn skill_dir(raw: &str) -> Result<PathBuf, String> {
    match raw {
        "" => Err("give a skill folder, or builtin".into()),
        "builtin" | graph::builtin::DIR => Ok(PathBuf::from(graph::builtin::DIR)),
        _ => Ok(PathBuf::from(raw)),
    }
}

fn main() -> ExitCode {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let file = match agent::config::ConfigFile::find(&args)
        .map(|path| agent::config::ConfigFile::read(&path))
        .transpose()
    {
        Ok(file) => file,
        Err(err) => {
            eprintln!("odyssey: {err}");
            return ExitCode::from(2);
        }
    };
    // The built-in library's version is part of odyssey's.
    let version: &'static str = Box::leak(
        format!(
            "{} (built-in library: {})",
            env!("CARGO_PKG_VERSION"),
            graph::builtin::version()
        )
        .into_boxed_str(),
    );
    let command = agent::config::apply(Cli::command().version(version), file.as_ref());
    let cli = match Cli::from_arg_matches(&command.clone().get_matches_from(&args)) {
        Ok(cli) => cli,
        Err(err) => err.exit(),
    };
    agent::logging::init(
        cli.verbose.min(8) as i8 - cli.quiet.min(8) as i8,
        cli.log_format,
    );
    let runtime = tokio::runtime::Runtime::new().expect("tokio runtime");
    let code = match cli.command {
        Command::Exec {
            skill,
            args,
            connection,
            skills,
            timeout,
            watch: true,
            inspect,
            ..
        } => {
            let Some(inspect) = inspect_options(inspect) else {
                return ExitCode::from(2);
            };
            let rerun = Some((skill, args.iter().map(|arg| parse_skill_arg(arg)).collect()));
            let options = agent::serve::ServeOptions {
                watch: true,
                rerun,
                inspect,
                ..connection.serve_options(skills, timeout)
            };
            serve_exit(runtime.block_on(agent::serve::serve(options)))
        }
        Command::Exec {
            skill,
            args,
            connection,
            skills,
            timeout,
            no_prerequisites,
            watch: false,
            inspect,
        } => {
            let Some(inspect) = inspect_options(inspect) else {
                return ExitCode::from(2);
            };
            let request = ExecRequest {
                skill,
                args: args.iter().map(|arg| parse_skill_arg(arg)).collect(),
                world: connection.world(),
                auth: connection.auth(),
                server: connection.server,
                username: connection.username,
                skills_dirs: skills.dirs,
                time_limit: Duration::from_secs_f64(timeout),
                prerequisites: !no_prerequisites,
                inspect,
            };
            match runtime.block_on(exec(request)) {
                Ok(report) => {
                    println!(
                        "{}",
                        serde_json::to_string_pretty(&report).expect("report serialises")
                    );
                    if report.run.outcome.success {
                        ExitCode::SUCCESS
                    } else {
                        ExitCode::from(1)
                    }
                }
                Err(err) => {
                    eprintln!("odyssey exec: {err}");
                    ExitCode::from(2)
                }
            }
        }
        Command::Serve {
            connection,
            skills,
            watch,
            operators,
            timeout,
            inspect,
        } => {
            let Some(inspect) = inspect_options(inspect) else {
                return ExitCode::from(2);
            };
            let options = agent::serve::ServeOptions {
                watch,
                operators,
                inspect,
                ..connection.serve_options(skills, timeout)
            };
            serve_exit(runtime.block_on(agent::serve::serve(options)))
        }
        Command::Skills {
            command: SkillsCommand::List { skills },
        } => inspect(&skills, |graph, _| {
            print!("{}", agent::inspect::skills_list(graph));
            Ok(true)
        }),
        Command::Run {
            goal,
            explore: _,
            mode,
            llm,
            top_k,
            max_iterations,
            max_ticks,
            task_timeout,
            trace,
            reconnect_tries,
            reconnect_backoff,
            embedding_model,
            connection,
            skills,
            inspect,
        } => {
            let Some(inspect) = inspect_options(inspect) else {
                return ExitCode::from(2);
            };
            let llm = match llm.config() {
                Ok(llm) => llm,
                Err(err) => {
                    eprintln!("odyssey run: {err}");
                    return ExitCode::from(2);
                }
            };
            let options = agent::run::RunOptions {
                mode: if goal.is_none() {
                    agent::prompts::Mode::Explore
                } else {
                    mode
                },
                goal,
                llm,
                top_k,
                max_iterations,
                max_ticks,
                task_limit: Duration::from_secs_f64(task_timeout),
                trace,
                reconnect_tries,
                reconnect_backoff: Duration::from_secs_f64(reconnect_backoff),
                world: connection.world(),
                auth: connection.auth(),
                server: connection.server,
                username: connection.username,
                skills_dirs: skills.dirs,
                embedding_model,
                reset_first: false,
                finale: Vec::new(),
                inspect,
            };
            match runtime.block_on(agent::run::run(options)) {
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
                    ExitCode::from(2)
                }
            }
        }
        Command::Skills {
            command:
                SkillsCommand::Search {
                    query,
                    top,
                    bm25,
                    embedding_model,
                    skills,
                },
        } => inspect(&skills, |graph, _| {
            let retriever = if bm25 {
                agent::retrieval::Retriever::bm25_only(graph)
            } else {
                let (retriever, note) =
                    agent::retrieval::Retriever::new(graph, embedding_model.as_deref());
                if let Some(note) = note {
                    eprintln!("{note}");
                }
                retriever
            };
            eprintln!("ranked by {}", retriever.name());
            let ranked = retriever.search(&query, top);
            if ranked.is_empty() {
                println!("no skill matches {query:?}");
            }
            for (rank, hit) in ranked.iter().enumerate() {
                println!("{:2}. {:32} {:.3}", rank + 1, hit.skill, hit.score);
            }
            Ok(!ranked.is_empty())
        }),
        Command::Skills {
            command: SkillsCommand::Export { dir, force },
        } => match graph::builtin::export(&dir, force) {
            Ok(count) => {
                eprintln!(
                    "wrote {count} skill files of the built-in library ({}) to {}",
                    graph::builtin::version(),
                    dir.display()
                );
                ExitCode::SUCCESS
            }
            Err(err) => {
                eprintln!("odyssey skills export: {err}");
                ExitCode::from(2)
            }
        },
        Command::Check { skills } => inspect(&skills, |graph, problems| {
            let (report, ok) = agent::inspect::check_report(graph, problems)?;
            print!("{report}");
            Ok(ok)
        }),
        Command::Graph {
            skill,
            format,
            reverse,
            skills,
        } => inspect(&skills, |graph, problems| {
            warn_errors(problems);
            print!(
                "{}",
                agent::inspect::graph_output(graph, skill.as_deref(), format, reverse)?
            );
            Ok(true)
        }),
        Command::Plan {
            skill,
            inventory,
            server,
            username,
            json,
            skills,
        } => inspect(&skills, |graph, problems| {
            warn_errors(problems);
            let inventory = match (inventory, server) {
                (Some(path), _) => agent::inspect::read_inventory(&path)?,
                (None, Some(server)) => {
                    runtime.block_on(agent::exec::remote_inventory(&server, &username))?
                }
                (None, None) => graph::Inventory::default(),
            };
            match graph.plan(&skill, &inventory, graph::DEFAULT_MAX_DEPTH) {
                Ok(plan) if json => println!("{}", serde_json::to_string_pretty(&plan)?),
                Ok(plan) => print!("{plan}"),
                Err(err) => anyhow::bail!("{err}"),
            }
            Ok(true)
        }),
        Command::Config => {
            match &file {
                Some(file) => println!("# config file: {}", file.path.display()),
                None => println!(
                    "# no config file (--config FILE, ${}, or ./{} when there is one)",
                    agent::config::CONFIG_VARIABLE,
                    agent::config::FILE_NAME
                ),
            }
            println!("# flags given to a command override all of these");
            print!(
                "{}",
                agent::config::render(&agent::config::effective(&command, file.as_ref(), |name| {
                    std::env::var(name).ok()
                }))
            );
            ExitCode::SUCCESS
        }
        Command::Bench {
            suite: Some(suite), ..
        } => runtime.block_on(bench_suite(suite)),
        Command::Bench {
            process_runs,
            suite: None,
        } => match runtime.block_on(agent::perf::run(process_runs)) {
            Ok(()) => ExitCode::SUCCESS,
            Err(err) => {
                eprintln!("odyssey bench: {err:#}");
                ExitCode::from(2)
            }
        },
    };
    // `serve` leaves a read of stdin pending, which a normal runtime drop would wait for.
    runtime.shutdown_background();
    code
}

/// Runs a benchmark suite, prints its table and writes its files.
async fn bench_suite(suite: BenchSuite) -> ExitCode {
    use agent::benchmark::{combat, exploration, farming, programmatic};
    let outcome: anyhow::Result<()> = async {
        match suite {
            BenchSuite::Tasks {
                tasks,
                limit_minutes,
                common,
            } => {
                let options = common.options(tasks, &programmatic::TASKS, limit_minutes)?;
                let bar = Progress::new(options.tasks.len() * options.runs, "runs");
                let results = programmatic::run(&options, |step| {
                    bar.step(step, |run| {
                        format!(
                            "{} (seed {}): {:.1} s, {}",
                            run.task,
                            run.seed,
                            run.seconds,
                            run.error.as_deref().unwrap_or("done")
                        )
                    })
                })
                .await?;
                drop(bar);
                print!("{}", programmatic::markdown(&results));
                write_json(common.json.as_deref(), &results)
            }
            BenchSuite::Farming {
                tasks,
                limit_minutes,
                common,
            } => {
                let options = common.options(tasks, &farming::TASKS, limit_minutes)?;
                let bar = Progress::new(options.tasks.len() * options.runs, "runs");
                let results = farming::run(&options, |step| {
                    bar.step(step, |run| {
                        let outcome = if run.success { "done" } else { "failed" };
                        format!(
                            "{} (seed {}): {:.1} s, {outcome}: {}",
                            run.task, run.seed, run.seconds, run.ended
                        )
                    })
                })
                .await?;
                drop(bar);
                print!("{}", farming::markdown(&results));
                write_json(common.json.as_deref(), &results)
            }
            BenchSuite::Combat {
                tasks,
                rounds,
                limit_minutes,
                common,
            } => {
                let options = combat::Options {
                    suite: common.options(tasks, &combat::TASKS, limit_minutes)?,
                    rounds,
                };
                let bar = Progress::new(options.suite.tasks.len() * options.suite.runs, "runs");
                let results = combat::run(&options, |step| {
                    bar.step(step, |run| {
                        let outcome = if run.success { "won" } else { "lost" };
                        format!(
                            "{} (seed {}): {outcome} in {} round(s)",
                            run.task,
                            run.seed,
                            run.rounds.len()
                        )
                    })
                })
                .await?;
                drop(bar);
                print!("{}", combat::markdown(&results));
                write_json(common.json.as_deref(), &results)
            }
            BenchSuite::Explore {
                iterations,
                task_minutes,
                plot,
                common,
            } => {
                let options = exploration::Options {
                    runs: common.runs.max(1),
                    first_seed: common.first_seed,
                    iterations,
                    task_limit: Duration::from_secs_f64(task_minutes * 60.0),
                    setup: common.setup()?,
                };
                let bar = Progress::new(options.runs, "runs");
                let report = |run: &exploration::Run| {
                    let items = run.progress.last().map_or(0, |last| last.distinct_items);
                    bar.finished(&format!(
                        "seed {}: {} iterations, {items} distinct items; {}",
                        run.seed,
                        run.progress.len(),
                        run.ended
                    ));
                };
                let results = exploration::run(&options, report).await?;
                drop(bar);
                print!("{}", exploration::markdown(&results));
                if let Some(path) = &plot {
                    exploration::plot(&results, path).map_err(|err| {
                        anyhow::anyhow!("cannot draw {}: {err:#}", path.display())
                    })?;
                }
                write_json(common.json.as_deref(), &results)
            }
        }
    }
    .await;
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("odyssey bench: {err:#}");
            ExitCode::from(2)
        }
    }
}

fn write_json(
    path: Option<&std::path::Path>,
    results: &impl serde::Serialize,
) -> anyhow::Result<()> {
    let Some(path) = path else { return Ok(()) };
    std::fs::write(path, serde_json::to_string_pretty(results)?)
        .map_err(|err| anyhow::anyhow!("cannot write {}: {err}", path.display()))
}

/// A duration on the command line (seconds or minutes, as the flag says): a finite number above
/// zero, so `--timeout -1` is a clear error instead of a panic in `Duration::from_secs_f64`.
fn duration(raw: &str) -> Result<f64, String> {
    match raw.parse::<f64>() {
        Ok(value) if value.is_finite() && value > 0.0 && value < 1e9 => Ok(value),
        Ok(_) => Err(format!("{raw} is not a duration: give a number above 0")),
        Err(_) => Err(format!("{raw} is not a number")),
    }
}

/// Loads the library and hands it to `command`; exit 1 when it reports failure, 2 on errors.
fn inspect(
    skills: &SkillDirs,
    command: impl FnOnce(&graph::SkillGraph, &[graph::Problem]) -> anyhow::Result<bool>,
) -> ExitCode {
    let outcome =
        agent::inspect::load(&skills.dirs).and_then(|(graph, problems)| command(&graph, &problems));
    match outcome {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(err) => {
            eprintln!("odyssey: {err:#}");
            ExitCode::from(2)
        }
    }
}

fn warn_errors(problems: &[graph::Problem]) {
    for problem in problems.iter().filter(|p| p.is_error()) {
        eprintln!("{problem}");
    }
}

/// The inspector's options, or `None` after saying why they are refused.
fn inspect_options(args: InspectArgs) -> Option<Option<agent::inspector::InspectOptions>> {
    args.options()
        .map_err(|err| eprintln!("odyssey: {err}"))
        .ok()
}

fn serve_exit(outcome: Result<(), agent::exec::ExecError>) -> ExitCode {
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("odyssey: {err}");
            ExitCode::from(2)
        }
    }
}
