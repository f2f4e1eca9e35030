//! `odyssey bench`'s command line: the numbers (`crate::benchmark::numbers`), and the paper's
//! suites with their flags, progress, tables, JSON recording and `--resume`.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use crate::cli::args::{LlmArgs, SkillDirs, duration};
use crate::cli::progress::Progress;

/// `odyssey bench`'s flags.
#[derive(clap::Args)]
pub struct BenchCommand {
    /// How many `odyssey exec` processes to time against the bundled server (0 skips).
    #[arg(long, default_value_t = 3)]
    pub process_runs: usize,
    /// The GGUF file whose speed to measure beside llama.cpp's (default: the Gemma 3 270M file
    /// `scripts/setup` puts in models/, when it is there).
    #[arg(long)]
    pub llm_model: Option<PathBuf>,
    /// How many bots to measure in one `odyssey serve` beside as many Mineflayer bots, idle
    /// and acting (measured after the process runs: --process-runs 0 skips both).
    #[arg(long, value_delimiter = ',', default_values_t = [1, 10, 50], value_parser = clap::value_parser!(u16).range(1..=1000))]
    pub bots: Vec<u16>,
    #[command(subcommand)]
    pub suite: Option<BenchSuite>,
}

impl BenchCommand {
    pub fn run(self, runtime: &tokio::runtime::Runtime) -> ExitCode {
        match self.suite {
            Some(suite) => runtime.block_on(bench_suite(suite)),
            None => match runtime.block_on(crate::benchmark::numbers::run(
                self.process_runs,
                self.llm_model
                    .or_else(crate::llm::local::bundled_model)
                    .as_deref(),
                &self
                    .bots
                    .iter()
                    .copied()
                    .map(usize::from)
                    .collect::<Vec<_>>(),
            )) {
                Ok(()) => ExitCode::SUCCESS,
                Err(err) => {
                    eprintln!("odyssey bench: {err:#}");
                    ExitCode::from(2)
                }
            },
        }
    }
}

#[derive(clap::Subcommand)]
pub enum BenchSuite {
    /// The paper's five programmatic tasks (crafting table, wooden, stone and iron tool,
    /// diamond), each from an empty inventory on fresh worlds, through the agent:
    /// time and success rate within 2, 5, 10 and 15 minutes, as Table 1 shows them.
    Tasks {
        /// Only these tasks (crafting-table, wooden-tool, stone-tool, iron-tool, diamond); all by default.
        #[arg(long, value_delimiter = ',', value_parser = parse_task)]
        tasks: Vec<crate::benchmark::programmatic::Task>,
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
        tasks: Vec<crate::benchmark::farming::Task>,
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
        tasks: Vec<crate::benchmark::combat::Task>,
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
    /// Only the many-bots numbers of `odyssey bench`: resident memory and CPU of N bots in one
    /// `odyssey serve`, idle and acting, beside N Mineflayer bots in one Node.js process and in
    /// N processes, on one bundled server.
    Bots {
        #[arg(long, value_delimiter = ',', default_values_t = [1, 10, 50], value_parser = clap::value_parser!(u16).range(1..=1000))]
        counts: Vec<u16>,
    },
    /// Joins the --json files of a suite's shards (--shard I/K) into the file one invocation
    /// would have written, and prints its table.
    Merge {
        /// The shards' results files, in any order.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Write the merged results here (an existing file is replaced).
        #[arg(long)]
        json: Option<PathBuf>,
    },
}

/// Merges `files` as results of the suite `R`, prints the table, writes `json`.
fn merge_files<R: crate::benchmark::merge::Mergeable>(
    files: &[PathBuf],
    json: Option<&std::path::Path>,
    markdown: fn(&R) -> String,
) -> anyhow::Result<ExitCode> {
    let merged = crate::benchmark::merge::merge(crate::benchmark::merge::read::<R>(files)?)?;
    print!("{}", markdown(&merged));
    if let Some(path) = json {
        crate::benchmark::write_atomically(path, &merged)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// What every benchmark suite takes.
#[derive(clap::Args)]
pub struct BenchArgs {
    /// Runs per task; run i plays on the bundled server's world of seed FIRST_SEED + i.
    #[arg(long, default_value_t = 5)]
    pub runs: usize,
    #[arg(long, default_value_t = 1)]
    pub first_seed: i64,
    /// The bundled server's world for each run, from the run's seed: vanilla (vanilla 26.1's
    /// terrain, caves, lava and ore heights: finding the ores is part of the task, as in the
    /// paper) or generated (flat grass, the ores squeezed into 32 blocks of rock).
    #[arg(long, default_value = "vanilla", value_parser = ["vanilla", "generated"])]
    pub world: String,
    /// A 26.1 server where the bot is op, instead of a bundled test server per run (each run
    /// then starts with respawnAndClear).
    #[arg(long)]
    pub server: Option<String>,
    /// Also write the results as JSON here, again after every run (an existing file is
    /// refused unless --resume).
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Go on with the suite whose --json file records some runs already: those are not run
    /// again (same tasks and seeds are recognised by name and seed).
    #[arg(long, requires = "json")]
    pub resume: bool,
    /// Runs played at once: each on a bundled server of its own, or with --server each as a
    /// bot of its own (benchmark, benchmark2, ...) reset far from the others.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..=64))]
    pub parallel: u16,
    /// Play only the I-th of K shares of the runs (every K-th run from the I-th, 1 <= I <= K),
    /// for spreading a suite over K machines; `odyssey bench merge` joins their --json files.
    #[arg(long, value_name = "I/K", value_parser = parse_shard)]
    pub shard: Option<(usize, usize)>,
    #[command(flatten)]
    pub llm: LlmArgs,
    #[arg(long)]
    pub embedding_model: Option<PathBuf>,
    #[command(flatten)]
    pub skills: SkillDirs,
}

impl BenchArgs {
    /// The suite's options: the tasks asked for, or all of them.
    fn options<T: Clone>(
        &self,
        tasks: Vec<T>,
        all: &[T],
        limit_minutes: f64,
    ) -> Result<crate::benchmark::Options<T>, crate::llm::LlmError> {
        Ok(crate::benchmark::Options {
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

    fn setup(&self) -> Result<crate::benchmark::Setup, crate::llm::LlmError> {
        Ok(crate::benchmark::Setup {
            server: self.server.clone(),
            world: self.world.clone(),
            llm: self.llm.client()?,
            skills_dirs: self.skills.dirs.clone(),
            embedding_model: self.embedding_model.clone(),
            lanes: crate::benchmark::Lanes::new(self.parallel as usize),
            commit: crate::benchmark::commit_of_runs(self.json.as_deref().filter(|_| self.resume)),
        })
    }
}

/// `I/K` with 1 <= I <= K, as the 0-based shard and the count.
fn parse_shard(text: &str) -> Result<(usize, usize), String> {
    let parsed = text.split_once('/').and_then(|(i, k)| {
        Some((
            i.trim().parse::<usize>().ok()?,
            k.trim().parse::<usize>().ok()?,
        ))
    });
    match parsed {
        Some((i, k)) if (1..=k).contains(&i) => Ok((i - 1, k)),
        _ => Err(format!(
            "{text:?} is not a shard I/K with 1 <= I <= K (for example 2/4)"
        )),
    }
}

fn parse_task(name: &str) -> Result<crate::benchmark::programmatic::Task, String> {
    crate::benchmark::programmatic::task_named(name).ok_or_else(|| {
        format!("no task {name}: crafting-table, wooden-tool, stone-tool, iron-tool or diamond")
    })
}

fn parse_combat_task(name: &str) -> Result<crate::benchmark::combat::Task, String> {
    let names: Vec<String> = crate::benchmark::combat::TASKS
        .iter()
        .map(|task| task.name.replace(", ", "+").replace(' ', "-"))
        .collect();
    crate::benchmark::combat::task_named(name)
        .ok_or_else(|| format!("no task {name}: {}", names.join(", ")))
}

fn parse_farming_task(name: &str) -> Result<crate::benchmark::farming::Task, String> {
    let names: Vec<String> = crate::benchmark::farming::TASKS
        .iter()
        .map(|task| task.name.replace(' ', "-"))
        .collect();
    crate::benchmark::farming::task_named(name)
        .ok_or_else(|| format!("no task {name}: {}", names.join(", ")))
}

/// Runs a benchmark suite, prints its table and writes its files: the JSON after every run,
/// so a suite cut short (Ctrl-C, a run that could not start) keeps what it finished and
/// `--resume` goes on from there.
async fn bench_suite(suite: BenchSuite) -> ExitCode {
    use crate::benchmark::{combat, exploration, farming, programmatic};
    let outcome: anyhow::Result<ExitCode> = async {
        match suite {
            BenchSuite::Bots { counts } => {
                let server = tokio::task::spawn_blocking(
                    crate::session::bundled_server::BundledServer::start,
                )
                .await??;
                let counts: Vec<usize> = counts.into_iter().map(usize::from).collect();
                crate::benchmark::many_bots::run(&server, &counts).await?;
                Ok(ExitCode::SUCCESS)
            }
            BenchSuite::Merge { files, json } => {
                let json = json.as_deref();
                match crate::benchmark::merge::benchmark_of(&files[0])?.as_str() {
                    programmatic::BENCHMARK => merge_files(&files, json, programmatic::markdown),
                    farming::BENCHMARK => merge_files(&files, json, farming::markdown),
                    combat::BENCHMARK => merge_files(&files, json, combat::markdown),
                    exploration::BENCHMARK => merge_files(&files, json, exploration::markdown),
                    other => anyhow::bail!(
                        "{} holds results of {other:?}, which odyssey does not know",
                        files[0].display()
                    ),
                }
            }
            BenchSuite::Tasks {
                tasks,
                limit_minutes,
                common,
            } => {
                let options = common.options(tasks, &programmatic::TASKS, limit_minutes)?;
                let finished = common
                    .play(&options, programmatic::BENCHMARK, |run| {
                        format!(
                            "{} (seed {}): {:.1} s, {}",
                            run.task,
                            run.seed,
                            run.seconds,
                            run.error.as_deref().unwrap_or("done")
                        )
                    })
                    .await?;
                common.conclude(finished, programmatic::markdown, |results| {
                    results.runs.len()
                })
            }
            BenchSuite::Farming {
                tasks,
                limit_minutes,
                common,
            } => {
                let options = common.options(tasks, &farming::TASKS, limit_minutes)?;
                let finished = common
                    .play(&options, farming::BENCHMARK, |run| {
                        let outcome = if run.success { "done" } else { "failed" };
                        format!(
                            "{} (seed {}): {:.1} s, {outcome}: {}",
                            run.task, run.seed, run.seconds, run.ended
                        )
                    })
                    .await?;
                common.conclude(finished, farming::markdown, |results| results.runs.len())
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
                let finished = common
                    .play(&options, combat::BENCHMARK, |run| {
                        let outcome = if run.success { "won" } else { "lost" };
                        format!(
                            "{} (seed {}): {outcome} in {} round(s)",
                            run.task,
                            run.seed,
                            run.rounds.len()
                        )
                    })
                    .await?;
                common.conclude(finished, combat::markdown, |results| results.runs.len())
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
                let finished = common
                    .play(&options, exploration::BENCHMARK, |run| {
                        let items = run.progress.last().map_or(0, |last| last.distinct_items);
                        format!(
                            "seed {}: {} iterations, {items} distinct items; {}",
                            run.seed,
                            run.progress.len(),
                            run.ended
                        )
                    })
                    .await?;
                if let Some(path) = &plot {
                    exploration::plot(&finished.value, path).map_err(|err| {
                        anyhow::anyhow!("cannot draw {}: {err:#}", path.display())
                    })?;
                }
                common.conclude(finished, exploration::markdown, |results| {
                    results.runs.len()
                })
            }
        }
    }
    .await;
    match outcome {
        Ok(code) => code,
        Err(err) => {
            eprintln!("odyssey bench: {err:#}");
            ExitCode::from(2)
        }
    }
}

impl BenchArgs {
    /// Plays `suite` with a progress bar whose lines `describe` each run, resuming from and
    /// saving to `--json`.
    async fn play<S>(
        &self,
        suite: &S,
        benchmark: &str,
        describe: impl Fn(&S::Run) -> String,
    ) -> anyhow::Result<crate::benchmark::Finished<S::Results>>
    where
        S: crate::benchmark::Suite,
        S::Run: serde::de::DeserializeOwned,
        S::Results: serde::Serialize,
    {
        let previous = self.previous(benchmark)?;
        let spread = crate::benchmark::Spread {
            parallel: usize::from(self.parallel),
            shard: self.shard.unwrap_or((0, 1)),
        };
        let bar = Progress::new(
            spread.share(suite.tasks().len() * suite.seeds().len()),
            "runs",
        );
        let finished = crate::benchmark::run(
            suite,
            previous,
            |step| bar.step(step, &describe),
            |results| self.save(results),
            spread,
        )
        .await;
        drop(bar);
        Ok(finished)
    }

    /// The runs to skip: those `--resume` finds in `--json`. Without `--resume`, an existing
    /// results file is refused rather than written over.
    fn previous<R: serde::de::DeserializeOwned>(&self, benchmark: &str) -> anyhow::Result<Vec<R>> {
        match (&self.json, self.resume) {
            (Some(path), true) => crate::benchmark::recorded(path, benchmark),
            (Some(path), false) if path.exists() => anyhow::bail!(
                "{} exists: give --resume to go on with the runs it records, or remove it",
                path.display()
            ),
            _ => Ok(Vec::new()),
        }
    }

    /// Writes the results so far to `--json`, when given.
    fn save(&self, results: &impl serde::Serialize) -> anyhow::Result<()> {
        match &self.json {
            Some(path) => crate::benchmark::write_atomically(path, results),
            None => Ok(()),
        }
    }

    /// The table and the JSON of what finished, and how the suite ended: 0 when every run
    /// did; 130 after Ctrl-C and 2 after another stop, each said on stderr with how to go on.
    fn conclude<R: serde::Serialize>(
        &self,
        finished: crate::benchmark::Finished<R>,
        markdown: fn(&R) -> String,
        runs: fn(&R) -> usize,
    ) -> anyhow::Result<ExitCode> {
        print!("{}", markdown(&finished.value));
        self.save(&finished.value)?;
        let Some(why) = finished.stopped else {
            return Ok(ExitCode::SUCCESS);
        };
        let resume = match &self.json {
            Some(path) => format!(
                "run it again with --resume to go on ({} holds them)",
                path.display()
            ),
            None => "give --json FILE to keep them and --resume to go on".to_string(),
        };
        eprintln!(
            "odyssey bench: stopped after {} finished runs: {why:#}; {resume}",
            runs(&finished.value)
        );
        let interrupted = why
            .downcast_ref::<crate::commands::exec::ExecError>()
            .is_some_and(|err| matches!(err, crate::commands::exec::ExecError::Interrupted));
        Ok(ExitCode::from(if interrupted { 130 } else { 2 }))
    }
}
