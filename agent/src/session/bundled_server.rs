//! The bundled test server (`tests/server/`, flying-squid speaking Minecraft 26.1): started on a
//! free loopback port for `odyssey exec` without `--server` and for the end-to-end tests.

use std::io::{BufRead, BufReader};
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::{Arc, Mutex, mpsc};
use std::time::Duration;

/// The line the server prints once clients can connect.
const READY_LINE: &str = "odyssey-test-server ready";
/// flying-squid is ready about a second after start; allow for a cold, loaded machine.
const READY_TIMEOUT: Duration = Duration::from_secs(60);

#[derive(Debug, thiserror::Error)]
pub enum ServerError {
    #[error(
        "no server given, and the bundled test server is not at {0}: it is a development aid that lives in a checkout of odyssey \
         (tests/server, found above the binary or named by ODYSSEY_TEST_SERVER_DIR); give --server HOST:PORT"
    )]
    Missing(PathBuf),
    #[error("`npm ci` in {dir} failed ({status}); is Node.js with npm installed?")]
    Install { dir: PathBuf, status: String },
    #[error("could not start `node {script}`: {source}")]
    Spawn {
        script: PathBuf,
        source: std::io::Error,
    },
    #[error("no free port on 127.0.0.1: {0}")]
    NoPort(std::io::Error),
    #[error("the test server did not print its ready line within {timeout:?}; its log:\n{log}")]
    NotReady { timeout: Duration, log: String },
    #[error("the test server exited before it was ready; its log:\n{log}")]
    Exited { log: String },
}

/// Which world the test server generates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum World {
    /// flying-squid's superflat grass: bedrock, three dirt, grass at y 4.
    #[default]
    Flat,
    /// `tests/server/lib/world-generator.js`: trees, ponds, stone and ores at depth, the same
    /// world for the same seed.
    Generated { seed: i64 },
    /// `tests/server/lib/vanilla-generator.js`: vanilla 26.1's shape from y -64 to 319
    /// (oceans, rivers, hills, mountains, biomes, caves, ravines, lava, ores at vanilla's
    /// heights and rates), the same world for the same seed.
    Vanilla { seed: i64 },
}

impl World {
    /// The name `--world` takes, and the test server's.
    pub fn name(&self) -> &'static str {
        match self {
            World::Flat => "flat",
            World::Generated { .. } => "generated",
            World::Vanilla { .. } => "vanilla",
        }
    }

    /// The world called `name` (one of [`World::NAMES`]), seeded with `seed` where it takes one.
    pub fn named(name: &str, seed: i64) -> Option<World> {
        match name {
            "flat" => Some(World::Flat),
            "generated" => Some(World::Generated { seed }),
            "vanilla" => Some(World::Vanilla { seed }),
            _ => None,
        }
    }

    pub const NAMES: [&'static str; 3] = ["flat", "generated", "vanilla"];

    fn seed(&self) -> Option<i64> {
        match self {
            World::Flat => None,
            World::Generated { seed } | World::Vanilla { seed } => Some(*seed),
        }
    }
}

/// How long a server whose stdin closed may take to remove its world and exit before it is
/// killed.
const STOP_GRACE: Duration = Duration::from_secs(5);

/// A running test server; dropping it stops the server process.
pub struct BundledServer {
    child: Child,
    /// Held open: the server exits when its stdin closes, so even a killed parent leaves no
    /// orphan. Closing it is how the server is asked to stop.
    stdin: Option<ChildStdin>,
    port: u16,
    log: Arc<Mutex<String>>,
    /// The world's temporary folder, as the ready line names it.
    world_folder: WorldFolder,
}

/// The world folder the ready line names, filled in by the thread that reads stdout.
type WorldFolder = Arc<Mutex<Option<PathBuf>>>;

impl BundledServer {
    /// The server folder: `ODYSSEY_TEST_SERVER_DIR`, else `tests/server` of the checkout the
    /// binary sits in (found in the folders above it, as for `target/debug/odyssey`); no path
    /// of the build machine is compiled in, so a binary copied elsewhere says it has none.
    pub fn default_dir() -> PathBuf {
        if let Some(dir) = std::env::var_os("ODYSSEY_TEST_SERVER_DIR") {
            return PathBuf::from(dir);
        }
        let exe_dir = crate::exe_dir().unwrap_or_default();
        exe_dir
            .ancestors()
            .map(|dir| dir.join("tests/server"))
            .find(|dir| dir.join("start.js").is_file())
            .unwrap_or_else(|| exe_dir.join("tests/server"))
    }

    /// Installs the server's npm packages when missing, starts it on a free port and waits for
    /// its ready line.
    pub fn start() -> Result<Self, ServerError> {
        Self::start_in(&Self::default_dir(), World::Flat)
    }

    /// The same with the generated world of `seed`.
    pub fn start_generated(seed: i64) -> Result<Self, ServerError> {
        Self::start_in(&Self::default_dir(), World::Generated { seed })
    }

    pub fn start_in(dir: &Path, world: World) -> Result<Self, ServerError> {
        Self::start_on(dir, world, free_port().map_err(ServerError::NoPort)?)
    }

    /// The same on a given port (a server that comes back where it was).
    pub fn start_on(dir: &Path, world: World, port: u16) -> Result<Self, ServerError> {
        let script = dir.join("start.js");
        if !script.is_file() {
            return Err(ServerError::Missing(dir.to_path_buf()));
        }
        install_packages(dir)?;
        let mut child = Command::new("node")
            .arg(&script)
            .args(["--port", &port.to_string()])
            .args(["--world", world.name()])
            .args(
                world
                    .seed()
                    .map(|seed| ["--seed".to_string(), seed.to_string()])
                    .into_iter()
                    .flatten(),
            )
            .current_dir(dir)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|source| ServerError::Spawn {
                script: script.clone(),
                source,
            })?;
        let stdin = child.stdin.take().expect("stdin is piped");
        let log = Arc::new(Mutex::new(String::new()));
        let world_folder = Arc::new(Mutex::new(None));
        let (ready_tx, ready_rx) = mpsc::channel();
        let stdout = child.stdout.take().expect("stdout is piped");
        let stderr = child.stderr.take().expect("stderr is piped");
        collect_lines(stdout, log.clone(), Some((ready_tx, world_folder.clone())));
        collect_lines(stderr, log.clone(), None);

        let mut server = BundledServer {
            child,
            stdin: Some(stdin),
            port,
            log,
            world_folder,
        };
        match ready_rx.recv_timeout(READY_TIMEOUT) {
            Ok(()) => Ok(server),
            Err(mpsc::RecvTimeoutError::Timeout) => {
                server.stop();
                Err(ServerError::NotReady {
                    timeout: READY_TIMEOUT,
                    log: server.log(),
                })
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                server.stop();
                // The pipes are closed, but the stderr thread may still be copying its last lines.
                std::thread::sleep(Duration::from_millis(100));
                Err(ServerError::Exited { log: server.log() })
            }
        }
    }

    pub fn port(&self) -> u16 {
        self.port
    }

    /// `127.0.0.1:PORT`, as `--server` takes it.
    pub fn address(&self) -> String {
        format!("127.0.0.1:{}", self.port)
    }

    /// Everything the server printed so far.
    pub fn log(&self) -> String {
        self.log.lock().expect("log lock").clone()
    }

    /// The folder the server keeps its world in while it runs (it is removed when it stops).
    pub fn world_folder(&self) -> Option<PathBuf> {
        self.world_folder.lock().expect("world lock").clone()
    }

    /// Asks the server to stop by closing its stdin, so that it removes its world folder, and
    /// kills it only if it has not exited within [`STOP_GRACE`]. A kill leaves the folder behind
    /// (one per run in the system's temporary folder), so it is removed here then.
    fn stop(&mut self) {
        drop(self.stdin.take());
        let deadline = std::time::Instant::now() + STOP_GRACE;
        while matches!(self.child.try_wait(), Ok(None)) && std::time::Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(20));
        }
        if matches!(self.child.try_wait(), Ok(None)) {
            let _ = self.child.kill();
        }
        let _ = self.child.wait();
        if let Some(folder) = self.world_folder() {
            let _ = std::fs::remove_dir_all(folder);
        }
    }
}

impl Drop for BundledServer {
    fn drop(&mut self) {
        self.stop();
    }
}

/// Whether `node_modules` holds what the lock file asks for: npm writes its own copy of the
/// lock (`node_modules/.package-lock.json`) when it installs, so a lock file changed since
/// (a checkout that added a package) is newer than that copy.
fn installed(dir: &Path) -> bool {
    let modified = |path: &Path| {
        std::fs::metadata(path)
            .and_then(|meta| meta.modified())
            .ok()
    };
    match (
        modified(&dir.join("package-lock.json")),
        modified(&dir.join("node_modules/.package-lock.json")),
    ) {
        (Some(lock), Some(installed)) => installed >= lock,
        // No lock file to compare with: a folder of packages is taken as it is.
        (None, _) => dir.join("node_modules").is_dir(),
        (Some(_), None) => false,
    }
}

fn install_packages(dir: &Path) -> Result<(), ServerError> {
    if installed(dir) {
        return Ok(());
    }
    tracing::info!(dir = %dir.display(), "installing the test server's npm packages");
    let status = Command::new("npm")
        .args(["ci", "--no-audit", "--no-fund"])
        .current_dir(dir)
        .stdout(Stdio::null())
        .status();
    match status {
        Ok(status) if status.success() => Ok(()),
        Ok(status) => Err(ServerError::Install {
            dir: dir.to_path_buf(),
            status: status.to_string(),
        }),
        Err(err) => Err(ServerError::Install {
            dir: dir.to_path_buf(),
            status: err.to_string(),
        }),
    }
}

fn free_port() -> std::io::Result<u16> {
    Ok(TcpListener::bind("127.0.0.1:0")?.local_addr()?.port())
}

/// Copies a pipe into the shared log on a thread (so the pipe never fills), signalling
/// `ready` at the ready line and keeping the world folder it names.
fn collect_lines(
    pipe: impl std::io::Read + Send + 'static,
    log: Arc<Mutex<String>>,
    ready: Option<(mpsc::Sender<()>, WorldFolder)>,
) {
    std::thread::spawn(move || {
        for line in BufReader::new(pipe).lines().map_while(Result::ok) {
            {
                let mut log = log.lock().expect("log lock");
                log.push_str(&line);
                log.push('\n');
            }
            if let Some((ready, world_folder)) = &ready
                && line.starts_with(READY_LINE)
            {
                *world_folder.lock().expect("world lock") = line
                    .split_once(" world=")
                    .map(|(_, folder)| PathBuf::from(folder));
                let _ = ready.send(());
            }
        }
    });
}
