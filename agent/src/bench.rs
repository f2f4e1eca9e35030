//! `odyssey bench`: how fast the engine is, in numbers printed, never asserted.

use std::sync::Arc;
use std::time::{Duration, Instant};

use engine::fake_backend::FakeBot;
use engine::{Engine, SkillLibrary};

use crate::bundled_server::BundledServer;

const BENCH_SKILLS: &[(&str, &str)] = &[
    ("noop", "async function noop(bot) { return 1; }"),
    (
        "syncOps",
        "async function syncOps(bot, n) { let y = 0; for (let i = 0; i < n; i++) y += bot.entity.position.y; return y; }",
    ),
    ("asyncOps", "async function asyncOps(bot, n) { for (let i = 0; i < n; i++) await bot.waitForTicks(0); return n; }"),
];
const SYNC_CALLS: u32 = 200_000;
const ASYNC_CALLS: u32 = 50_000;
const STARTS: usize = 5;

/// Runs the benchmarks and prints one line per number. `process_runs` is how many times the
/// whole `odyssey exec` process is started against the bundled server (0 skips it).
pub async fn run(process_runs: usize) -> anyhow::Result<()> {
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
    println!("engine start to first skill done (in-memory bot): {}", summary(&mut starts));

    let engine = Engine::start(Arc::new(FakeBot::new()), library)?;
    for (skill, calls, what) in [
        ("syncOps", SYNC_CALLS, "op round trip, sync (bot.entity.position)"),
        ("asyncOps", ASYNC_CALLS, "op round trip, async (await bot.waitForTicks(0))"),
    ] {
        let outcome = engine.run(skill, vec![calls.into()], Duration::from_secs(120)).await?;
        anyhow::ensure!(outcome.success, "{skill} failed: {:?}", outcome.error);
        let per_call = outcome.elapsed.as_secs_f64() / calls as f64;
        println!("{what}: {:.2} µs per call ({calls} calls)", per_call * 1e6);
    }

    if process_runs > 0 {
        let server = tokio::task::spawn_blocking(BundledServer::start).await??;
        let mut startups = Vec::new();
        for run in 0..process_runs {
            let output = tokio::process::Command::new(std::env::current_exe()?)
                .args(["exec", "noop", "--skills", skills.path().to_str().unwrap_or_default()])
                .args(["--server", &server.address(), "--username", &format!("bench{run}")])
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
    }
    Ok(())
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
