//! Live inspection (`--inspect HOST:PORT`): a WebSocket that streams what the bot does as
//! typed JSON events and takes commands, and a web page, shipped inside the binary, that shows
//! the dependency graph, the running plan, the inventory and the event log. The protocol is
//! `docs/inspect-protocol.md`.
//!
//! Viewers never slow the bot: each has a bounded buffer of the latest events, and one that
//! falls behind is told how many it missed instead of being waited for.

mod commands;
mod events;
mod server;

use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use axum::extract::ws::Utf8Bytes;
use engine::Engine;
use protocol::Bot;
use serde::Serialize;
use tokio::sync::{broadcast, mpsc};

pub use commands::{Command, ViewerRequest};
pub use events::AgentEvent;

/// Events kept for each viewer; a viewer further behind misses the oldest.
pub const VIEWER_BUFFER: usize = 1024;
/// The latest events a viewer gets when it connects, so a page opened late shows the plan
/// already running and what just happened.
pub const REPLAYED: usize = 256;

/// Where the inspector listens, the token it wants when not on loopback, and the web origins
/// besides its own page that may use it.
#[derive(Clone, Debug)]
pub struct InspectOptions {
    pub address: SocketAddr,
    pub token: Option<String>,
    /// Origins (`https://dash.example.org`) whose pages may connect, besides the inspector's.
    pub origins: Vec<String>,
}

impl InspectOptions {
    /// Refuses to serve beyond loopback without a token.
    pub fn new(address: SocketAddr, token: Option<String>) -> Result<InspectOptions, String> {
        let token = token.filter(|token| !token.is_empty());
        if !address.ip().is_loopback() && token.is_none() {
            return Err(format!(
                "--inspect {address} is not a loopback address: give a token with --inspect-token or ODYSSEY_INSPECT_TOKEN"
            ));
        }
        Ok(InspectOptions {
            address,
            token,
            origins: Vec::new(),
        })
    }

    /// Lets pages from `origins` use the inspector too; each is `scheme://host[:port]`.
    pub fn allow_origins(mut self, origins: Vec<String>) -> Result<InspectOptions, String> {
        for origin in &origins {
            let parsed = url::Url::parse(origin).map_err(|err| {
                format!("--inspect-origin {origin:?} is not an origin such as https://dash.example.org: {err}")
            })?;
            if parsed.origin().ascii_serialization() != origin.trim_end_matches('/') {
                return Err(format!(
                    "--inspect-origin {origin:?} is not an origin: give only scheme://host[:port], as {}",
                    parsed.origin().ascii_serialization()
                ));
            }
        }
        self.origins = origins
            .into_iter()
            .map(|origin| origin.trim_end_matches('/').to_string())
            .collect();
        Ok(self)
    }
}

/// Which command answers: it sets what `hello` tells and which commands are taken.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum InspectedMode {
    Exec,
    Serve,
    Run,
}

impl InspectedMode {
    fn name(self) -> &'static str {
        match self {
            InspectedMode::Exec => "exec",
            InspectedMode::Serve => "serve",
            InspectedMode::Run => "run",
        }
    }
}

/// The bot as a viewer is first told of it (with the commands its mode takes).
#[derive(Clone, Debug, Serialize)]
struct Hello {
    mode: InspectedMode,
    username: String,
    server: String,
    skills: usize,
}

/// The live inspector of one bot: the event stream, and the engine it controls. The bots of
/// one process (`serve --bots N`) share the listening server; a viewer picks one with
/// `?bot=NAME` (the first when it names none).
#[derive(Clone)]
pub struct Inspector {
    shared: Arc<Shared>,
    address: SocketAddr,
    /// Every bot's inspector on this address, the first one first.
    bots: Arc<parking_lot::RwLock<Vec<Inspector>>>,
}

struct Shared {
    events: broadcast::Sender<Utf8Bytes>,
    /// The latest events; locked while one is sent, so a viewer joining gets each event once.
    history: parking_lot::Mutex<std::collections::VecDeque<Utf8Bytes>>,
    seq: AtomicU64,
    hello: parking_lot::Mutex<Hello>,
    token: Option<String>,
    origins: Vec<String>,
    /// Weak: the engine's listener holds the inspector, and the command owns the engine.
    engine: parking_lot::Mutex<std::sync::Weak<Engine>>,
    /// Where `run` and `reload` go, for the modes that take them.
    requests: parking_lot::Mutex<Option<mpsc::Sender<ViewerRequest>>>,
}

impl Shared {
    /// A bot's stream, with no events yet and no engine followed.
    fn new(hello: Hello, token: Option<String>, origins: Vec<String>) -> Arc<Shared> {
        let (events, _) = broadcast::channel(VIEWER_BUFFER);
        Arc::new(Shared {
            events,
            history: parking_lot::Mutex::new(std::collections::VecDeque::with_capacity(REPLAYED)),
            seq: AtomicU64::new(0),
            hello: parking_lot::Mutex::new(hello),
            token,
            origins,
            engine: parking_lot::Mutex::new(std::sync::Weak::new()),
            requests: parking_lot::Mutex::new(None),
        })
    }
}

#[derive(Debug, thiserror::Error)]
#[error("cannot listen for viewers on {address}: {source}")]
pub struct InspectError {
    address: SocketAddr,
    source: std::io::Error,
}

impl Inspector {
    /// Binds the address and serves the page and the socket in the background.
    pub async fn start(
        options: &InspectOptions,
        mode: InspectedMode,
        username: &str,
        server: &str,
    ) -> Result<Inspector, InspectError> {
        let listener = tokio::net::TcpListener::bind(options.address)
            .await
            .map_err(|source| InspectError {
                address: options.address,
                source,
            })?;
        let address = listener.local_addr().map_err(|source| InspectError {
            address: options.address,
            source,
        })?;
        let shared = Shared::new(
            Hello {
                mode,
                username: username.into(),
                server: server.into(),
                skills: 0,
            },
            options.token.clone(),
            options.origins.clone(),
        );
        let bots = Arc::new(parking_lot::RwLock::new(Vec::new()));
        let inspector = Inspector {
            shared,
            address,
            bots,
        };
        inspector.bots.write().push(inspector.clone());
        server::spawn(listener, inspector.clone());
        // Where to look, for a person and for scripts (the e2e tests read it); the token is
        // the viewer's to add, never written out.
        let query = if options.token.is_some() {
            "?token=<the token>"
        } else {
            ""
        };
        eprintln!("inspector: http://{address}/{query}");
        Ok(inspector)
    }

    /// An inspector for another bot of this process, on the same address: viewers reach it
    /// with `?bot=USERNAME`.
    pub fn for_bot(&self, username: &str) -> Inspector {
        let hello = self.shared.hello.lock().clone();
        let inspector = Inspector {
            shared: Shared::new(
                Hello {
                    username: username.into(),
                    skills: 0,
                    ..hello
                },
                self.shared.token.clone(),
                self.shared.origins.clone(),
            ),
            address: self.address,
            bots: self.bots.clone(),
        };
        self.bots.write().push(inspector.clone());
        inspector
    }

    /// The inspector of the bot named `username` (`None`: the first), or why there is none.
    fn pick(&self, username: Option<&str>) -> Result<Inspector, String> {
        let found = {
            let bots = self.bots.read();
            match username {
                None => bots.first().cloned(),
                Some(username) => bots
                    .iter()
                    .find(|bot| bot.shared.hello.lock().username == username)
                    .cloned(),
            }
        };
        found.ok_or_else(|| {
            format!(
                "no bot {:?} here: the bots are {}",
                username.unwrap_or_default(),
                self.usernames().join(", ")
            )
        })
    }

    /// The names of the bots this address serves, the first one first.
    fn usernames(&self) -> Vec<String> {
        self.bots
            .read()
            .iter()
            .map(|bot| bot.shared.hello.lock().username.clone())
            .collect()
    }

    /// The address it listens on (the port chosen when 0 was asked for).
    pub fn address(&self) -> SocketAddr {
        self.address
    }

    /// Sends an event to every viewer, numbered and timed. Never waits.
    pub fn publish(&self, event: &impl Serialize) {
        let mut history = self.shared.history.lock();
        let event = stamped(event, self.shared.seq.fetch_add(1, Ordering::Relaxed) + 1);
        if history.len() == REPLAYED {
            history.pop_front();
        }
        history.push_back(event.clone());
        // No viewer is no error: the event is for nobody.
        let _ = self.shared.events.send(event);
    }

    /// The latest events, and the stream of those after them.
    fn join(&self) -> (Vec<Utf8Bytes>, broadcast::Receiver<Utf8Bytes>) {
        let history = self.shared.history.lock();
        (
            history.iter().cloned().collect(),
            self.shared.events.subscribe(),
        )
    }

    /// Follows `engine` and `bot` from now on: their runs, plans, inventory and chat reach the
    /// viewers, and `stop` stops the engine's run. Called again after a reconnection.
    pub fn attach(&self, engine: Arc<Engine>, bot: Arc<Bot>) {
        self.shared.hello.lock().skills = engine.library().graph.library.skills.len();
        let inspector = self.clone();
        let inventory_bot = bot.clone();
        engine.on_event(move |event| {
            inspector.publish(event);
            let ended = matches!(
                event,
                engine::EngineEvent::SkillFinished { .. } | engine::EngineEvent::SkillFailed { .. }
            );
            if ended && let Ok(items) = inventory_bot.inventory() {
                inspector.publish(&AgentEvent::inventory(&items));
            }
        });
        *self.shared.engine.lock() = Arc::downgrade(&engine);
        let mut chat = bot.subscribe_chat();
        let inspector = self.clone();
        tokio::spawn(async move {
            loop {
                match chat.recv().await {
                    Ok(line) => inspector.publish(&AgentEvent::Chat {
                        username: line.username,
                        message: line.message,
                    }),
                    Err(broadcast::error::RecvError::Lagged(_)) => continue,
                    Err(broadcast::error::RecvError::Closed) => return,
                }
            }
        });
    }

    /// Takes `run` and `reload` from viewers into `requests` (`serve` does; the others refuse them).
    pub fn take_requests(&self, requests: mpsc::Sender<ViewerRequest>) {
        *self.shared.requests.lock() = Some(requests);
    }

    /// A viewer's first message: the bot, the commands this mode takes, and every bot the
    /// address serves.
    fn hello(&self) -> Utf8Bytes {
        #[derive(Serialize)]
        #[serde(tag = "type", rename = "hello")]
        struct Greeting<'a> {
            #[serde(flatten)]
            bot: &'a Hello,
            commands: &'a [&'a str],
            bots: Vec<String>,
        }
        let commands: &[&str] = if self.shared.requests.lock().is_some() {
            &["run", "stop", "reload"]
        } else {
            &["stop"]
        };
        // Before this bot's hello is locked: the names are read from every bot's, this one's too.
        let bots = self.usernames();
        stamped(
            &Greeting {
                bot: &self.shared.hello.lock(),
                commands,
                bots,
            },
            0,
        )
    }

    fn engine(&self) -> Option<Arc<Engine>> {
        self.shared.engine.lock().upgrade()
    }
}

/// An event as viewers get it: its fields, `seq` (0 for a viewer's own messages: its hello,
/// replies, what it missed) and `time`.
fn stamped(event: &impl Serialize, seq: u64) -> Utf8Bytes {
    let mut fields = serde_json::to_value(event).expect("inspector events serialise");
    fields["seq"] = seq.into();
    fields["time"] = now_millis().into();
    fields.to_string().into()
}

fn now_millis() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|since| since.as_millis() as u64)
        .unwrap_or(0)
}

#[cfg(test)]
mod tests;
