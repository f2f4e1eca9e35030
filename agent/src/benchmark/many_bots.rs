//! `odyssey bench`'s many-bots numbers: resident memory and CPU of N bots in one `odyssey serve`
//! process, idle and then each running a skill in a loop, beside N Mineflayer bots in one
//! Node.js process and in N processes (`tests/server/bench/mineflayer-bot.js`), doing the same
//! on the same server in the same run.

use std::time::Duration;

use tokio::io::{AsyncBufReadExt, AsyncWriteExt};
use tokio::process::{Child, Command};

use crate::session::bundled_server::BundledServer;

/// How long connected bots are left to settle before they are measured.
const SETTLE: Duration = Duration::from_secs(5);
/// How long CPU time is counted over, idle and then acting.
const WINDOW: Duration = Duration::from_secs(10);
/// How long all the bots of one measurement may take to be in the world.
const CONNECT_LIMIT: Duration = Duration::from_secs(300);
/// Rounds of the acting loop: longer than the settle and the window together.
const ACT_ROUNDS: u32 = 100;
/// `/proc/PID/stat` counts CPU time in USER_HZ ticks, 100 a second on Linux whatever the
/// kernel's own tick rate.
const TICKS_PER_SECOND: f64 = 100.0;

/// What the bots do when acting, every half second each: turn their head, and search the
/// loaded chunks for the 16 nearest grass blocks within 16 blocks (Mineflayer's findBlocks).
/// The Mineflayer script does the same calls.
pub const PACE: &str = "async function pace(bot, rounds) {
  const grass = bot.registry.blocksByName.grass_block.id;
  for (let i = 0; i < rounds; i++) {
    await bot.look(i * 0.3, 0);
    bot.findBlocks({ matching: grass, maxDistance: 16, count: 16 });
    await bot.waitForTicks(10);
  }
}
";

/// Memory and CPU of a set of processes over one window.
#[derive(Clone, Copy, Debug)]
struct Footprint {
    resident_kib: u64,
    /// Of `resident_kib`, what is not pages of files (the binary's own code and data, shared
    /// with the page cache and with other processes running the same binary).
    anonymous_kib: u64,
    /// Percent of one core.
    cpu_percent: f64,
}

impl std::fmt::Display for Footprint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{:.1} MiB ({:.1} anonymous), {:.1}% CPU",
            self.resident_kib as f64 / 1024.0,
            self.anonymous_kib as f64 / 1024.0,
            self.cpu_percent
        )
    }
}

struct Measured {
    idle: Footprint,
    acting: Footprint,
}

/// Prints the three rows for each bot count.
pub async fn run(server: &BundledServer, counts: &[usize]) -> anyhow::Result<()> {
    let skills = tempfile::tempdir()?;
    std::fs::write(skills.path().join("pace.js"), PACE)?;
    let script = BundledServer::default_dir().join("bench/mineflayer-bot.js");
    for (round, &count) in counts.iter().enumerate() {
        let odyssey = measure_odyssey(server, skills.path(), count, round).await?;
        println!(
            "bots: odyssey serve, {count} bots in one process: idle {}; acting {} ({:.2} MiB per bot acting)",
            odyssey.idle,
            odyssey.acting,
            odyssey.acting.resident_kib as f64 / 1024.0 / count as f64
        );
        let ratio = |other: &Measured| {
            other.acting.resident_kib as f64 / odyssey.acting.resident_kib.max(1) as f64
        };
        for processes in [1, count] {
            if processes == count && count == 1 {
                continue;
            }
            match measure_mineflayer(server, &script, count, processes, round).await {
                Ok(mineflayer) => println!(
                    "bots: Mineflayer 4.39, {count} bots in {processes} Node.js process{}: idle {}; acting {} ({:.1}x odyssey's memory acting)",
                    if processes == 1 { "" } else { "es" },
                    mineflayer.idle,
                    mineflayer.acting,
                    ratio(&mineflayer)
                ),
                Err(err) => println!(
                    "bots: Mineflayer, {count} bots in {processes} processes: not measured ({err:#}); `npm ci` in tests/server installs it"
                ),
            }
        }
    }
    Ok(())
}

async fn measure_odyssey(
    server: &BundledServer,
    skills: &std::path::Path,
    count: usize,
    round: usize,
) -> anyhow::Result<Measured> {
    // The whole built-in library beside the loop's skill: what a deployed bot carries (its
    // files compiled at first use), not an engine with one skill in it.
    let mut child = spawn(Command::new(std::env::current_exe()?).args([
        "serve",
        "--server",
        &server.address(),
        "--skills",
        "builtin",
        "--skills",
        skills.to_str().unwrap_or_default(),
        "--username",
        &format!("ody{round}b"),
        "--bots",
        &count.to_string(),
        "--timeout",
        "3600",
    ]))?;
    let mut lines = tokio::io::BufReader::new(child.stdout.take().expect("piped")).lines();
    let mut ready = 0;
    tokio::time::timeout(CONNECT_LIMIT, async {
        while ready < count {
            match lines.next_line().await? {
                Some(line) if line.contains("\"event\":\"ready\"") => ready += 1,
                Some(_) => {}
                None => anyhow::bail!("odyssey serve exited with {ready} of {count} bots ready"),
            }
        }
        Ok(())
    })
    .await
    .map_err(|_| {
        anyhow::anyhow!("only {ready} of {count} bots were ready in {CONNECT_LIMIT:?}")
    })??;
    // What it prints from now on is not read: keep the pipe from filling.
    tokio::spawn(async move { while let Ok(Some(_)) = lines.next_line().await {} });
    let mut children = vec![child];
    let measured = measure(&mut children, "run @all pace 100").await;
    for child in &mut children {
        let _ = child.kill().await;
    }
    measured
}

async fn measure_mineflayer(
    server: &BundledServer,
    script: &std::path::Path,
    count: usize,
    processes: usize,
    round: usize,
) -> anyhow::Result<Measured> {
    let per_process = count / processes;
    let mut children = Vec::with_capacity(processes);
    for process in 0..processes {
        let mut child = spawn(
            Command::new("node")
                .arg(script)
                .arg(server.address())
                .arg(format!("mf{round}p{process}b"))
                .arg(per_process.to_string())
                .arg(ACT_ROUNDS.to_string()),
        )?;
        let mut lines = tokio::io::BufReader::new(child.stdout.take().expect("piped")).lines();
        let first = tokio::time::timeout(CONNECT_LIMIT, lines.next_line()).await;
        anyhow::ensure!(
            matches!(first, Ok(Ok(Some(_)))),
            "process {process} printed nothing within {CONNECT_LIMIT:?}"
        );
        children.push(child);
    }
    let measured = measure(&mut children, "act").await;
    for child in &mut children {
        let _ = child.kill().await;
    }
    measured
}

fn spawn(command: &mut Command) -> anyhow::Result<Child> {
    Ok(command
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .kill_on_drop(true)
        .spawn()?)
}

/// Settles, counts a window idle, writes `act` to every process, settles and counts a window
/// acting.
async fn measure(children: &mut [Child], act: &str) -> anyhow::Result<Measured> {
    let pids: Vec<u32> = children.iter().filter_map(Child::id).collect();
    anyhow::ensure!(pids.len() == children.len(), "a process exited");
    tokio::time::sleep(SETTLE).await;
    let idle = footprint(&pids).await?;
    for child in children.iter_mut() {
        let stdin = child.stdin.as_mut().expect("piped");
        stdin.write_all(format!("{act}\n").as_bytes()).await?;
        stdin.flush().await?;
    }
    tokio::time::sleep(SETTLE).await;
    let acting = footprint(&pids).await?;
    Ok(Measured { idle, acting })
}

/// The processes' resident memory together at the end of a window, and their CPU over it.
async fn footprint(pids: &[u32]) -> anyhow::Result<Footprint> {
    let before = cpu_ticks(pids)?;
    tokio::time::sleep(WINDOW).await;
    let after = cpu_ticks(pids)?;
    let (mut resident_kib, mut anonymous_kib) = (0, 0);
    for pid in pids {
        // Read once, so that both figures are of the same moment.
        let status = std::fs::read_to_string(format!("/proc/{pid}/status"))
            .map_err(|err| anyhow::anyhow!("process {pid} has no status ({err}): it exited"))?;
        let field = |name: &str| {
            super::numbers::status_kib(&status, name)
                .ok_or_else(|| anyhow::anyhow!("process {pid}'s status has no {name}"))
        };
        resident_kib += field("VmRSS")?;
        anonymous_kib += field("RssAnon")?;
    }
    Ok(Footprint {
        resident_kib,
        anonymous_kib,
        cpu_percent: (after - before) as f64 / TICKS_PER_SECOND / WINDOW.as_secs_f64() * 100.0,
    })
}

/// User and system CPU time of the processes (all their threads), in USER_HZ ticks.
fn cpu_ticks(pids: &[u32]) -> anyhow::Result<u64> {
    let mut total = 0;
    for pid in pids {
        let stat = std::fs::read_to_string(format!("/proc/{pid}/stat"))?;
        total += stat_cpu_ticks(&stat)
            .ok_or_else(|| anyhow::anyhow!("cannot read /proc/{pid}/stat: {stat}"))?;
    }
    Ok(total)
}

/// utime + stime of one `/proc/PID/stat` line: fields 14 and 15, counted after the command
/// name, which is in parentheses and may hold spaces.
fn stat_cpu_ticks(stat: &str) -> Option<u64> {
    let after_name = &stat[stat.rfind(')')? + 1..];
    let mut fields = after_name.split_whitespace().skip(11);
    let user: u64 = fields.next()?.parse().ok()?;
    let system: u64 = fields.next()?.parse().ok()?;
    Some(user + system)
}

#[cfg(test)]
mod tests {
    #[test]
    fn cpu_ticks_are_read_after_a_command_name_with_spaces() {
        let stat =
            "4242 (azalea a) b) S 1 4242 4242 0 -1 4194560 100 0 0 0 37 5 0 0 20 0 9 0 1 2 3";
        assert_eq!(super::stat_cpu_ticks(stat), Some(42));
        assert_eq!(super::stat_cpu_ticks("4242 (node) S 1"), None);
    }
}
