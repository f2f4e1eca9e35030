//! What the end-to-end tests share: a bot of the test's own, the binary, waiting.

use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Output, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use agent::session::bundled_server::BundledServer;
use protocol::{Bot, ConnectOptions};
use serde_json::Value;

pub fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap()
}

/// A bot the test itself drives, e.g. to set the scene with commands.
pub fn connect(runtime: &tokio::runtime::Runtime, address: &str, username: &str) -> Bot {
    runtime
        .block_on(Bot::connect(ConnectOptions::new(address, username)))
        .unwrap_or_else(|err| panic!("{username} cannot connect: {err}"))
}

/// Runs the `odyssey` binary built for these tests.
pub fn odyssey(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_odyssey"))
        .args(args)
        .output()
        .expect("odyssey runs")
}

/// The JSON report `odyssey exec` printed.
pub fn exec_report(output: &Output) -> serde_json::Value {
    serde_json::from_slice(&output.stdout).unwrap_or_else(|err| {
        panic!(
            "stdout is no JSON report ({err}):\n{}\nstderr:\n{}",
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        )
    })
}

/// How many items of an inventory listing (`inventory_before`/`inventory_after` of a report)
/// match `pattern`: a name, or a glob with `*` such as `*_log`.
pub fn count_of(inventory: &serde_json::Value, pattern: &str) -> u64 {
    // The graph's own item patterns: the same globs skills' requirements use.
    let pattern = graph::ItemPattern::One(pattern.to_string());
    let matches = |name: &str| pattern.matches(name);
    inventory
        .as_array()
        .expect("an inventory is a list")
        .iter()
        .filter(|slot| slot["name"].as_str().is_some_and(matches))
        .map(|slot| slot["count"].as_u64().unwrap())
        .sum()
}

/// The JSON values of a file written one per line (a trace); none while it does not exist.
pub fn json_lines(path: &std::path::Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(path)
        .unwrap_or_default()
        .lines()
        .map(|line| {
            serde_json::from_str(line).unwrap_or_else(|err| panic!("not JSON ({err}): {line}"))
        })
        .collect()
}

/// Polls `condition` until it holds, failing the test with `what` after `limit`.
pub fn wait_until(what: &str, limit: Duration, mut condition: impl FnMut() -> bool) {
    let started = Instant::now();
    while !condition() {
        assert!(
            started.elapsed() < limit,
            "timed out after {limit:?} waiting until {what}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Runs one skill, given as source, with a bot of its own on a fresh test server, and returns
/// what it returned; a failing skill fails the test with the server's log.
pub fn run_skill(username: &str, skill: &str, source: &str, limit: Duration) -> serde_json::Value {
    run_skill_in(
        agent::session::bundled_server::World::Flat,
        username,
        skill,
        source,
        limit,
    )
}

/// The same on the given world.
pub fn run_skill_in(
    world: agent::session::bundled_server::World,
    username: &str,
    skill: &str,
    source: &str,
    limit: Duration,
) -> serde_json::Value {
    let skills = skill_folder(&[(skill, source)]);
    let server = agent::session::bundled_server::BundledServer::start_in(
        &agent::session::bundled_server::BundledServer::default_dir(),
        world,
    )
    .unwrap();
    let runtime = runtime();
    let bot = std::sync::Arc::new(connect(&runtime, &server.address(), username));
    let engine =
        engine::Engine::start(bot, engine::SkillLibrary::load_dir(skills.path()).unwrap()).unwrap();
    let outcome = runtime.block_on(engine.run(skill, vec![], limit)).unwrap();
    assert!(
        outcome.success,
        "{skill} failed: {:?}\nserver log:\n{}",
        outcome.error,
        server.log()
    );
    outcome.result
}

/// A temporary skill folder with a file `NAME.js` for each `(NAME, source)`.
pub fn skill_folder(files: &[(&str, &str)]) -> tempfile::TempDir {
    let folder = tempfile::tempdir().unwrap();
    for (name, source) in files {
        std::fs::write(folder.path().join(format!("{name}.js")), source).unwrap();
    }
    folder
}

/// `odyssey serve` with its stdin to write requests to and its JSON lines to read.
pub struct Serve {
    pub child: Child,
    stdin: ChildStdin,
    lines: mpsc::Receiver<Value>,
    /// What it wrote on stderr so far (also passed on to the test's stderr).
    log: std::sync::Arc<std::sync::Mutex<Vec<String>>>,
    /// The `ready` line.
    pub ready: Value,
}

impl Serve {
    /// `odyssey COMMAND... --server ... --skills ... EXTRA...`
    pub fn start(command: &[&str], server: &BundledServer, skills: &Path, extra: &[&str]) -> Serve {
        Serve::start_at(command, &server.address(), skills, extra)
    }

    /// The same with the server at `address`.
    pub fn start_at(command: &[&str], address: &str, skills: &Path, extra: &[&str]) -> Serve {
        let mut child = Command::new(env!("CARGO_BIN_EXE_odyssey"))
            .args(command)
            .args(["--server", address, "--skills", skills.to_str().unwrap()])
            .args(extra)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let stdin = child.stdin.take().unwrap();
        let log = std::sync::Arc::<std::sync::Mutex<Vec<String>>>::default();
        let stderr = BufReader::new(child.stderr.take().unwrap());
        let kept = log.clone();
        std::thread::spawn(move || {
            for line in stderr.lines().map_while(Result::ok) {
                eprintln!("{line}");
                kept.lock().unwrap().push(line);
            }
        });
        let (tx, lines) = mpsc::channel();
        let stdout = BufReader::new(child.stdout.take().unwrap());
        std::thread::spawn(move || {
            for line in stdout.lines().map_while(Result::ok) {
                let value: Value = serde_json::from_str(&line)
                    .unwrap_or_else(|err| panic!("not JSON ({err}): {line}"));
                if tx.send(value).is_err() {
                    return;
                }
            }
        });
        let ready = lines
            .recv_timeout(Duration::from_secs(60))
            .expect("odyssey serve printed a line");
        assert_eq!(ready["event"], "ready");
        Serve {
            child,
            stdin,
            lines,
            ready,
            log,
        }
    }

    /// Whether a line it wrote on stderr so far contains `text`.
    pub fn logged(&self, text: &str) -> bool {
        self.log
            .lock()
            .unwrap()
            .iter()
            .any(|line| line.contains(text))
    }

    /// Writes one request line on its stdin.
    pub fn send(&mut self, line: &str) {
        writeln!(self.stdin, "{line}").unwrap();
    }

    pub fn next(&mut self) -> Value {
        self.lines
            .recv_timeout(Duration::from_secs(60))
            .expect("odyssey serve printed a line")
    }

    /// The next line with this event; others (e.g. `unchanged`) are skipped.
    pub fn next_event(&mut self, event: &str) -> Value {
        loop {
            let line = self.next();
            if line["event"] == event {
                return line;
            }
            assert!(line["event"] == "unchanged", "expected {event}, got {line}");
        }
    }

    pub fn run(&mut self, request: &str) -> Value {
        writeln!(self.stdin, "run {request}").unwrap();
        self.next_event("run")
    }
}

impl Drop for Serve {
    fn drop(&mut self) {
        let _ = writeln!(self.stdin, "quit");
        for _ in 0..100 {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
        if !std::thread::panicking() {
            panic!("odyssey serve did not quit within 10 s of `quit`");
        }
    }
}

/// A node script of `tests/llm/` that serves on 127.0.0.1 and prints `listening on PORT`
/// once ready, started with `args` and `env`: the child, its stdin (it exits when that
/// closes) and the port.
pub fn node_server(
    script: &str,
    args: &[&std::ffi::OsStr],
    env: &[(&str, &str)],
) -> (Child, ChildStdin, u16) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/llm")
        .join(script);
    let mut child = Command::new("node")
        .arg(&path)
        .args(args)
        .envs(env.iter().copied())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap_or_else(|err| {
            panic!(
                "node cannot run {} ({err}): ./scripts/setup installs node's packages",
                path.display()
            )
        });
    let stdin = child.stdin.take().unwrap();
    let mut ready = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut ready)
        .unwrap();
    let port = ready
        .trim()
        .strip_prefix("listening on ")
        .and_then(|port| port.parse().ok())
        .unwrap_or_else(|| panic!("{script} is not ready: {ready:?}"));
    (child, stdin, port)
}
