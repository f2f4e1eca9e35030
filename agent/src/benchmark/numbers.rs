//! `odyssey bench`: how fast the engine is, in numbers printed, never asserted.

use std::sync::Arc;
use std::time::{Duration, Instant};

use engine::fake_backend::FakeBot;
use engine::{Engine, SkillLibrary};
use protocol::{Bot, ConnectOptions};

use crate::session::bundled_server::BundledServer;

const BENCH_SKILLS: &[(&str, &str)] = &[
    ("noop", "async function noop(bot) { return 1; }"),
    (
        "syncOps",
        "async function syncOps(bot, n) { let y = 0; for (let i = 0; i < n; i++) y += bot.entity.position.y; return y; }",
    ),
    (
        "asyncOps",
        "async function asyncOps(bot, n) { for (let i = 0; i < n; i++) await bot.waitForTicks(0); return n; }",
    ),
    (
        "findAround",
        "async function findAround(bot, radius) { return bot.findBlocks({ matching: 'dirt', maxDistance: radius, count: 1e6 }).length; }",
    ),
    (
        "stockLogs",
        "async function stockLogs(bot, n) { bot.chat(`/give ${bot.username} oak_log ${n}`); \
         for (let t = 0; t < 100 && bot.inventory.count('oak_log') < n; t++) await bot.waitForTicks(1); return bot.inventory.count('oak_log'); }",
    ),
    (
        "craftPlanks",
        "async function craftPlanks(bot, n) { const [r] = bot.recipesFor('oak_planks', null, 1, null); \
         for (let i = 0; i < n; i++) await bot.craft(r, 1, null); return bot.inventory.count('oak_planks'); }",
    ),
];
const CRAFTS: u32 = 10;
const SYNC_CALLS: u32 = 200_000;
const ASYNC_CALLS: u32 = 50_000;
const STARTS: usize = 5;

/// Runs the benchmarks and prints one line per number. `process_runs` is how many times the
/// whole `odyssey exec` process is started against the bundled server (0 skips it).
pub async fn run(
    process_runs: usize,
    language_model: Option<&std::path::Path>,
    bot_counts: &[usize],
) -> anyhow::Result<()> {
    let skills = tempfile::tempdir()?;
    for (name, source) in BENCH_SKILLS {
        std::fs::write(skills.path().join(format!("{name}.js")), source)?;
    }
    let library = SkillLibrary::load_dir(skills.path())?;

    let mut starts = Vec::new();
    for _ in 0..STARTS {
        let started = Instant::now();
        let engine = Engine::start(Arc::new(FakeBot::new()), library.clone())?;
        engine.run("noop", vec![], Duration::from_secs(10)).await?;
        starts.push(started.elapsed());
    }
    println!(
        "engine start to first skill done (in-memory bot): {}",
        summary(&mut starts)
    );

    let builtin = SkillLibrary::load(&[std::path::PathBuf::from(graph::builtin::DIR)])?;
    let loaded = Engine::start(Arc::new(FakeBot::new()), builtin)?;
    println!(
        "JavaScript heap of one engine with the built-in library loaded: {:.1} MiB (its limit: {} MiB, --skill-memory)",
        loaded.heap_used().await? as f64 / (1024.0 * 1024.0),
        engine::Limits::default().memory / (1024 * 1024)
    );
    drop(loaded);

    let engine = Engine::start(Arc::new(FakeBot::new()), library.clone())?;
    for (skill, calls, what) in [
        (
            "syncOps",
            SYNC_CALLS,
            "op round trip, sync (bot.entity.position)",
        ),
        (
            "asyncOps",
            ASYNC_CALLS,
            "op round trip, async (await bot.waitForTicks(0))",
        ),
    ] {
        let outcome = engine
            .run(skill, vec![calls.into()], Duration::from_secs(120))
            .await?;
        anyhow::ensure!(outcome.success, "{skill} failed: {:?}", outcome.error);
        let per_call = outcome.elapsed.as_secs_f64() / calls as f64;
        println!("{what}: {:.2} µs per call ({calls} calls)", per_call * 1e6);
    }

    skill_graph()?;
    retrieval()?;
    hot_reload().await?;
    inspector_events().await?;
    match language_model {
        Some(path) => {
            tokio::task::spawn_blocking({
                let path = path.to_path_buf();
                move || language_model_beside_llama_cpp(&path)
            })
            .await??
        }
        None => println!(
            "language model: not measured (no GGUF file: --llm-model FILE, or ./scripts/setup for Gemma 3 270M)"
        ),
    }

    if process_runs > 0 {
        let server = tokio::task::spawn_blocking(BundledServer::start).await??;
        live_bot(&server, &library).await?;
        let mut startups = Vec::new();
        for run in 0..process_runs {
            let output = tokio::process::Command::new(std::env::current_exe()?)
                .args([
                    "exec",
                    "noop",
                    "--skills",
                    skills.path().to_str().unwrap_or_default(),
                ])
                .args([
                    "--server",
                    &server.address(),
                    "--username",
                    &format!("bench{run}"),
                ])
                .output()
                .await?;
            let report: serde_json::Value = serde_json::from_slice(&output.stdout)?;
            let seconds = report["startup_seconds"].as_f64().unwrap_or_default();
            startups.push(Duration::from_secs_f64(seconds));
        }
        println!(
            "process start to first skill running (connect and spawn included, bundled server): {}",
            summary(&mut startups)
        );
        memory_beside_mineflayer(&server).await?;
        super::many_bots::run(&server, bot_counts).await?;
    }
    Ok(())
}

/// Tokens generated in the language-model benchmark.
const ANSWER_TOKENS: usize = 64;

/// A prompt of the agent's kind (instructions, worked examples, an observation) of about a
/// thousand tokens: past Gemma 3's sliding window, as the agent's prompts are.
fn benchmark_prompt() -> String {
    let mut prompt =
        String::from("You direct a bot in Minecraft. It acts only by running named skills.\n\n");
    for n in 1..=14 {
        prompt.push_str(&format!(
            "### Request\nTask: mine {n} oak logs\nInventory ({n}/36 slots used): oak_log x{n}, dirt x{}, \
             cobblestone x{}\nPosition: x={}.5, y=64.0, z={}.5\n\n### Answer\n{{\"skill\": \"mineWoodLog\", \"args\": [{n}]}}\n\n",
            2 * n,
            3 * n,
            7 * n,
            -3 * n
        ));
    }
    prompt.push_str("### Request\nTask: craft a furnace\nInventory (2/36 slots used): cobblestone x8\n\n### Answer\n");
    prompt
}

/// Prompt and generation speed of the embedded runner (`--llm-model`) and of llama.cpp
/// (`tests/llm/bench.mjs`, node-llama-cpp 3.21.1) on the same file, prompt and machine, each
/// on every core, one after the other.
fn language_model_beside_llama_cpp(path: &std::path::Path) -> anyhow::Result<()> {
    let prompt = benchmark_prompt();
    let started = Instant::now();
    let model = crate::llm::local::LocalModel::load(path)?;
    let load = started.elapsed();
    let resident = resident_kib();
    // A warm-up first, as llama.cpp's script has.
    model.complete("Warm-up.", 2, |_| {})?;
    let ours = model.complete(&prompt, ANSWER_TOKENS, |_| {})?;
    let rate = |tokens: usize, seconds: f64| tokens as f64 / seconds.max(1e-9);
    let (prompt_rate, answer_rate) = (
        rate(ours.prompt_tokens, ours.prompt_seconds),
        rate(ours.answer_tokens, ours.answer_seconds),
    );
    println!(
        "language model, embedded ({}, {}): loaded in {:.1} s; prompt {} tokens at {prompt_rate:.0} tokens/s; \
         generation {} tokens at {answer_rate:.1} tokens/s; {} KiB resident after loading",
        model.name(),
        model.architecture(),
        load.as_secs_f64(),
        ours.prompt_tokens,
        ours.answer_tokens,
        resident.map_or("?".into(), |kib| kib.to_string()),
    );
    drop(model);
    let dir = tempfile::tempdir()?;
    let prompt_file = dir.path().join("prompt.txt");
    std::fs::write(&prompt_file, &prompt)?;
    let script = BundledServer::default_dir().join("../llm/bench.mjs");
    let output = std::process::Command::new("node")
        .arg(&script)
        .arg(path)
        .arg(&prompt_file)
        .arg(ANSWER_TOKENS.to_string())
        .stderr(std::process::Stdio::null())
        .output();
    let reference: serde_json::Value = match output {
        Ok(output) if output.status.success() => serde_json::from_slice(
            output
                .stdout
                .split(|b| *b == b'\n')
                .rfind(|line| line.starts_with(b"{"))
                .unwrap_or_default(),
        )?,
        Ok(output) => {
            println!(
                "language model, llama.cpp: not measured ({} exited with {})",
                script.display(),
                output.status
            );
            return Ok(());
        }
        Err(err) => {
            println!(
                "language model, llama.cpp: not measured (node: {err}; `npm ci` in tests/llm installs it)"
            );
            return Ok(());
        }
    };
    let number = |key: &str| reference[key].as_f64().unwrap_or(f64::NAN);
    let (their_prompt, their_answer) = (
        number("prompt_tokens") / number("prompt_seconds"),
        number("answer_tokens") / number("answer_seconds"),
    );
    println!(
        "language model, llama.cpp (node-llama-cpp 3.21.1, same file and prompt): prompt {} tokens at {their_prompt:.0} tokens/s; \
         generation {} tokens at {their_answer:.1} tokens/s; embedded/llama.cpp: prompt {:.2}x, generation {:.2}x the speed",
        number("prompt_tokens"),
        number("answer_tokens"),
        prompt_rate / their_prompt,
        answer_rate / their_answer,
    );
    Ok(())
}

const EVENTS: u64 = 100_000;

/// What publishing an event costs the bot, with no viewer, with one that keeps up and with one
/// that never reads (whose events are dropped, not queued).
async fn inspector_events() -> anyhow::Result<()> {
    use futures_util::StreamExt;
    let options = crate::inspector::InspectOptions::new("127.0.0.1:0".parse()?, None)
        .map_err(anyhow::Error::msg)?;
    let inspector = crate::inspector::Inspector::start(
        &options,
        crate::inspector::InspectedMode::Serve,
        "bench",
        "none",
    )
    .await?;
    let url = format!("ws://{}/events", inspector.address());
    let event = serde_json::json!({ "type": "skill_finished", "skill": "craftPlanks", "seconds": 0.5, "result": 4, "chat": ["I crafted 4 oak_planks"] });
    let publish = |viewers: &str| {
        let started = Instant::now();
        for _ in 0..EVENTS {
            inspector.publish(&event);
        }
        let per_event = started.elapsed().as_secs_f64() / EVENTS as f64;
        println!(
            "inspector event published, {viewers}: {:.2} µs per event ({EVENTS} events)",
            per_event * 1e6
        );
    };
    publish("no viewer");
    let (reader, _) = tokio_tungstenite::connect_async(&url).await?;
    let reading = tokio::spawn(reader.for_each(|_| async {}));
    publish("one viewer reading");
    let (_stalled, _) = tokio_tungstenite::connect_async(&url).await?;
    publish("and one that never reads");
    reading.abort();
    println!(
        "memory: {} KiB resident after {} events with a viewer that never reads",
        resident_kib().unwrap_or(0),
        3 * EVENTS
    );
    Ok(())
}

/// How long a freshly connected bot is left to settle before its memory is read.
const SETTLE: Duration = Duration::from_secs(5);

/// Resident memory of a whole `odyssey serve` process with one connected bot, and of a Node.js
/// process with one Mineflayer bot (`tests/server/bench/mineflayer-bot.js`), on the same server.
async fn memory_beside_mineflayer(server: &BundledServer) -> anyhow::Result<()> {
    let mut odyssey = tokio::process::Command::new(std::env::current_exe()?);
    odyssey.args([
        "serve",
        "--server",
        &server.address(),
        "--username",
        "benchserve",
    ]);
    let odyssey_kib = settled_resident_kib(&mut odyssey).await?;
    println!(
        "memory: odyssey serve, one connected bot and the whole library loaded: {odyssey_kib} KiB resident"
    );
    let script = BundledServer::default_dir().join("bench/mineflayer-bot.js");
    let mut mineflayer = tokio::process::Command::new("node");
    mineflayer
        .arg(&script)
        .args([&server.address(), "benchmineflayer"]);
    match settled_resident_kib(&mut mineflayer).await {
        Ok(kib) => println!(
            "memory: Node.js with one connected Mineflayer bot (no skills loaded): {kib} KiB resident ({:.1}x odyssey)",
            kib as f64 / odyssey_kib as f64
        ),
        Err(err) => println!(
            "memory: Mineflayer not measured ({err:#}); `npm ci` in tests/server installs it"
        ),
    }
    Ok(())
}

/// Starts `command`, waits for its first line on stdout (it is in the world then) and `SETTLE`
/// more, reads its resident memory and stops it.
async fn settled_resident_kib(command: &mut tokio::process::Command) -> anyhow::Result<u64> {
    use tokio::io::AsyncBufReadExt;
    let mut child = command
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .kill_on_drop(true)
        .spawn()?;
    let stdout = child.stdout.take().expect("piped");
    let first = tokio::time::timeout(
        Duration::from_secs(60),
        tokio::io::BufReader::new(stdout).lines().next_line(),
    )
    .await;
    anyhow::ensure!(
        matches!(first, Ok(Ok(Some(_)))),
        "it printed nothing within a minute"
    );
    tokio::time::sleep(SETTLE).await;
    let pid = child.id().ok_or_else(|| anyhow::anyhow!("it exited"))?;
    let kib = resident_kib_of(&format!("/proc/{pid}/status"))
        .ok_or_else(|| anyhow::anyhow!("no VmRSS for {pid}"))?;
    child.kill().await?;
    Ok(kib)
}

const GRAPH_RUNS: usize = 20;
const PLAN_RUNS: u32 = 10_000;

/// Building and checking the bundled library, and planning mineDiamond from nothing.
fn skill_graph() -> anyhow::Result<()> {
    let dirs = [std::path::PathBuf::from(graph::builtin::DIR)];
    let mut builds = Vec::new();
    let mut built = None;
    for _ in 0..GRAPH_RUNS {
        let started = Instant::now();
        built = Some(SkillLibrary::load(&dirs)?);
        builds.push(started.elapsed());
    }
    let library = built.expect("built at least once");
    println!(
        "skill library read, parsed, built and checked ({} skills): {}",
        library.graph.library.skills.len(),
        summary(&mut builds)
    );
    let empty = graph::Inventory::default();
    let started = Instant::now();
    for _ in 0..PLAN_RUNS {
        std::hint::black_box(library.graph.plan(
            "mineDiamond",
            &empty,
            graph::DEFAULT_MAX_DEPTH,
        )?);
    }
    println!(
        "plan mineDiamond from an empty inventory: {:.1} µs per plan ({PLAN_RUNS} plans)",
        started.elapsed().as_secs_f64() * 1e6 / PLAN_RUNS as f64
    );
    Ok(())
}

/// Top-1 and top-5 accuracy of skill retrieval over the labelled subgoals, for BM25 and for
/// the sentence embeddings (when the model is installed).
fn retrieval() -> anyhow::Result<()> {
    let (graph, _) =
        crate::commands::offline::load(&[std::path::PathBuf::from(graph::builtin::DIR)])?;
    let labelled = crate::retrieval::labelled_subgoals();
    let print = |retriever: &crate::retrieval::Retriever| {
        let started = Instant::now();
        let (top1, top5) =
            crate::retrieval::accuracy(&labelled, |query, k| retriever.search(query, k));
        println!(
            "skill retrieval, {} ({} labelled subgoals): top-1 {:.1}%, top-5 {:.1}% ({:.1} ms per query)",
            retriever.name(),
            labelled.len(),
            100.0 * top1,
            100.0 * top5,
            started.elapsed().as_secs_f64() * 1e3 / labelled.len() as f64
        );
    };
    print(&crate::retrieval::Retriever::bm25_only(&graph));
    match crate::retrieval::Retriever::new(&graph, None) {
        (embeddings, None) => print(&embeddings),
        (_, Some(note)) => println!("skill retrieval, embeddings: not measured: {note}"),
    }
    Ok(())
}

const RELOADS: usize = 10;

/// From a file's write to the new version being active in a running engine, through the
/// watcher: one skill edited, and every file of the library rewritten at once.
async fn hot_reload() -> anyhow::Result<()> {
    let dir = tempfile::tempdir()?;
    graph::builtin::export(dir.path(), false)?;
    let dirs = vec![dir.path().to_path_buf()];
    let engine = Arc::new(Engine::start(
        Arc::new(FakeBot::new()),
        SkillLibrary::load(&dirs)?,
    )?);
    let reloader = Arc::new(crate::commands::reload::Reloader::new(engine, dirs.clone()));
    let (done_tx, mut done) = tokio::sync::mpsc::unbounded_channel();
    let handle = tokio::runtime::Handle::current();
    let on_change = {
        let reloader = reloader.clone();
        move || {
            let (reloader, done_tx) = (reloader.clone(), done_tx.clone());
            handle.spawn(async move { drop(done_tx.send(reloader.reload("watch").await)) });
        }
    };
    let _watcher = crate::commands::reload::watch(&dirs, on_change).map_err(anyhow::Error::msg)?;
    let files: Vec<std::path::PathBuf> = std::fs::read_dir(dir.path())?
        .filter_map(|entry| entry.ok().map(|entry| entry.path()))
        .collect();
    for (what, targets) in [
        ("one skill", &files[..1]),
        ("the whole library", &files[..]),
    ] {
        let mut samples = Vec::new();
        for round in 0..RELOADS {
            let started = Instant::now();
            for file in targets {
                // As editors save: a whole new file renamed over the old, so the watcher never
                // reads one half written.
                let source = std::fs::read_to_string(file)?;
                let staged = file.with_extension("js.saving");
                std::fs::write(&staged, format!("{source}// edit {round}\n"))?;
                std::fs::rename(&staged, file)?;
            }
            loop {
                match done.recv().await {
                    Some(crate::commands::reload::ReloadOutcome::Reloaded { .. }) => break,
                    Some(crate::commands::reload::ReloadOutcome::ReloadRejected {
                        problems,
                        ..
                    }) => {
                        anyhow::bail!("reload rejected: {problems:?}")
                    }
                    Some(_) => continue,
                    None => anyhow::bail!("the watcher stopped"),
                }
            }
            samples.push(started.elapsed());
            // Let the debouncer's burst for this round end before the next one starts.
            tokio::time::sleep(crate::commands::reload::DEBOUNCE * 3).await;
            while done.try_recv().is_ok() {}
        }
        println!(
            "hot reload, write to active ({what}, {} files, {}ms debounce included): {}",
            targets.len(),
            crate::commands::reload::DEBOUNCE.as_millis(),
            summary(&mut samples)
        );
    }
    Ok(())
}

/// Numbers that need a connected bot: world queries, crafting latency, memory.
async fn live_bot(server: &BundledServer, library: &SkillLibrary) -> anyhow::Result<()> {
    let rss_before = resident_kib();
    let bot = Arc::new(Bot::connect(ConnectOptions::new(server.address(), "benchlive")).await?);
    let engine = Engine::start(bot.clone(), library.clone())?;
    let rss_connected = resident_kib();
    for radius in [32, 64] {
        let outcome = engine
            .run("findAround", vec![radius.into()], Duration::from_secs(60))
            .await?;
        anyhow::ensure!(outcome.success, "findBlocks failed: {:?}", outcome.error);
        println!(
            "findBlocks over radius {radius} (loaded chunks, {} matches): {:.2} ms",
            outcome.result,
            outcome.elapsed.as_secs_f64() * 1e3
        );
    }
    let stocked = engine
        .run("stockLogs", vec![CRAFTS.into()], Duration::from_secs(30))
        .await?;
    anyhow::ensure!(stocked.success, "could not get logs: {:?}", stocked.error);
    let crafted = engine
        .run("craftPlanks", vec![CRAFTS.into()], Duration::from_secs(120))
        .await?;
    anyhow::ensure!(crafted.success, "crafting failed: {:?}", crafted.error);
    println!(
        "craft latency, planks in the 2x2 grid (test server): {:.1} ms per craft ({CRAFTS} crafts)",
        crafted.elapsed.as_secs_f64() * 1e3 / CRAFTS as f64
    );
    if let (Some(before), Some(connected)) = (rss_before, rss_connected) {
        println!(
            "memory: {connected} KiB resident with one connected bot and its engine ({} KiB for them)",
            connected - before
        );
    }
    bot.disconnect();
    Ok(())
}

/// This process's resident memory (Linux), in KiB.
fn resident_kib() -> Option<u64> {
    resident_kib_of("/proc/self/status")
}

pub(super) fn resident_kib_of(status: &str) -> Option<u64> {
    status_kib(&std::fs::read_to_string(status).ok()?, "VmRSS")
}

/// A `kB` field (`VmRSS`, `RssAnon`, ...) of the text of a `/proc/PID/status` file.
pub(super) fn status_kib(status: &str, field: &str) -> Option<u64> {
    let line = status.lines().find(|line| {
        line.strip_prefix(field)
            .is_some_and(|rest| rest.starts_with(':'))
    })?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// `median (min .. max, n runs)`.
fn summary(samples: &mut [Duration]) -> String {
    samples.sort();
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    format!(
        "median {:.1} ms (min {:.1}, max {:.1}, {} runs)",
        ms(samples[samples.len() / 2]),
        ms(samples[0]),
        ms(samples[samples.len() - 1]),
        samples.len()
    )
}
