//! `odyssey serve`: one connected bot that runs skills on request, for as long as it is told,
//! with hot reload. Requests come on stdin, one per line (`run SKILL [ARGS...]`, `reload`,
//! `stop`, `stop all`, `quit`), from the inspector, or in a private message from an operator
//! (`/msg BOT odyssey SECRET run ...`). Everything that happens is printed as one JSON object
//! per line. A lost connection is regained with backoff; requests wait in a bounded queue
//! meanwhile.

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use engine::Engine;
use protocol::Bot;
use serde::Serialize;
use tokio::io::AsyncBufReadExt;
use tokio::sync::{Notify, mpsc};
use tokio_util::sync::CancellationToken;

use crate::cli::args::{
    Connection, InspectArgs, SkillDirs, duration, inspect_options, operator_secret, serve_exit,
};
use crate::commands::exec::{ExecError, parse_skill_arg};
use crate::commands::reload::{ReloadOutcome, Reloader};
use crate::inspector::{AgentEvent, InspectOptions, InspectedMode, Inspector, ViewerRequest};
use crate::session::bundled_server::World;

/// What an operator's message starts with, before the secret and the request.
pub const CHAT_PREFIX: &str = "odyssey ";

/// Requests waiting for the bot at most; more are refused with the reason, never dropped
/// silently nor left to grow without bound.
pub const QUEUE: usize = 64;

/// The first wait before reconnecting, doubled after each failure up to [`MAX_BACKOFF`].
const FIRST_BACKOFF: Duration = Duration::from_secs(1);
const MAX_BACKOFF: Duration = Duration::from_secs(30);

#[derive(Clone, Debug)]
pub struct ServeOptions {
    pub server: Option<String>,
    pub world: World,
    /// The bot's name, or with several bots the stem of their numbered names.
    pub username: String,
    /// How many bots to serve, in one process and one azalea swarm.
    pub bots: usize,
    /// The bots' names, when given one by one (`--bot`, `bots` in the config file), in place
    /// of `username` numbered.
    pub names: Vec<String>,
    pub auth: protocol::Auth,
    pub skills_dirs: Vec<PathBuf>,
    /// Reload when a file in the skill folders changes.
    pub watch: bool,
    /// Players whose private messages carrying `operator_secret` are obeyed.
    pub operators: Vec<String>,
    /// What an operator's message must carry after `odyssey `: a name alone proves nothing on
    /// a server in offline mode, where anyone may join under any name.
    pub operator_secret: Option<String>,
    pub time_limit: Duration,
    /// `exec --watch`: run this at the start and again after every reload that took.
    pub rerun: Option<(String, Vec<serde_json::Value>)>,
    pub inspect: Option<InspectOptions>,
}

/// The longest name a Minecraft account may have.
const MAX_NAME: usize = 16;

/// The served bots' names: those given, or `username` alone, or `username1`..`usernameN`.
pub fn bot_names(username: &str, bots: usize, given: &[String]) -> Result<Vec<String>, String> {
    let names: Vec<String> = match (given, bots) {
        ([_, ..], _) => given.to_vec(),
        (_, 0) => return Err("--bots must be at least 1".into()),
        (_, 1) => vec![username.to_string()],
        _ => (1..=bots).map(|i| format!("{username}{i}")).collect(),
    };
    if let Some(long) = names.iter().find(|name| name.len() > MAX_NAME) {
        return Err(format!(
            "the bot name {long} is longer than Minecraft's {MAX_NAME} characters: give a shorter one"
        ));
    }
    let mut seen = std::collections::HashSet::new();
    match names.iter().find(|name| !seen.insert(name.as_str())) {
        Some(twice) => Err(format!("the bot name {twice} is given twice")),
        None => Ok(names),
    }
}

enum Request {
    Run {
        skill: String,
        args: Vec<serde_json::Value>,
    },
    Reload {
        cause: String,
    },
    Quit,
}

#[derive(Serialize)]
#[serde(tag = "event", rename_all = "snake_case")]
enum Note<'a> {
    Ready {
        server: &'a str,
        username: &'a str,
        entity_id: i32,
        skills: usize,
        watching: bool,
        inspector: Option<String>,
    },
    Run {
        #[serde(flatten)]
        run: &'a engine::ResolvedRun,
        entity_id: i32,
    },
    Invalid {
        line: &'a str,
        expected: &'a str,
    },
    /// A request not taken, and why (the queue is full).
    Refused {
        line: &'a str,
        reason: &'a str,
    },
    /// `stop` / `stop all`: whether a run was stopped, and whether the queue was emptied.
    Stopping {
        running: bool,
        queue_dropped: bool,
    },
    /// A queued run left out by `stop all`.
    Dropped {
        skill: &'a str,
        reason: &'a str,
    },
    Disconnected {
        reason: &'a str,
    },
    Reconnected {
        tries: u32,
        seconds: f64,
        entity_id: i32,
    },
    /// A bot that stopped serving (its engine died); the others go on.
    Ended {
        reason: &'a str,
    },
}

/// A note and the bot it is about (none for a line no bot took).
#[derive(Serialize)]
struct Said<'a, T> {
    #[serde(skip_serializing_if = "Option::is_none")]
    bot: Option<&'a str>,
    #[serde(flatten)]
    note: T,
}

fn print(bot: Option<&str>, note: impl Serialize) {
    let said = Said { bot, note };
    println!("{}", serde_json::to_string(&said).expect("notes serialise"));
}

const EXPECTED: &str = "run [@BOT|@all] SKILL [ARGS...], reload, stop [@BOT] [all] or quit";

/// The requests waiting for the bot, in order. A deque rather than a channel so that
/// `stop all` empties it at once: a request sent just after is taken, not refused behind runs
/// that are about to be dropped.
#[derive(Default)]
struct Queue {
    waiting: parking_lot::Mutex<VecDeque<Request>>,
    added: Notify,
}

impl Queue {
    /// Adds a request unless [`QUEUE`] are waiting; gives it back then.
    fn push(&self, request: Request) -> Result<(), Request> {
        let mut waiting = self.waiting.lock();
        if waiting.len() >= QUEUE {
            return Err(request);
        }
        waiting.push_back(request);
        drop(waiting);
        // Stores a permit when the loop is busy, so its next wait returns at once.
        self.added.notify_one();
        Ok(())
    }

    /// The oldest request, waiting for one when there is none.
    async fn next(&self) -> Request {
        loop {
            if let Some(request) = self.waiting.lock().pop_front() {
                return request;
            }
            self.added.notified().await;
        }
    }

    fn is_empty(&self) -> bool {
        self.waiting.lock().is_empty()
    }

    /// Takes the queued runs out (reloads and `quit` stay), oldest first.
    fn drain_runs(&self) -> Vec<String> {
        let mut dropped = Vec::new();
        self.waiting.lock().retain(|request| match request {
            Request::Run { skill, .. } => {
                dropped.push(skill.clone());
                false
            }
            _ => true,
        });
        dropped
    }
}

/// One bot's queue and what acts at once, beside it: `stop` cannot wait behind the runs it
/// stops.
#[derive(Clone)]
struct Requests {
    /// The bot's name.
    bot: Arc<str>,
    queue: Arc<Queue>,
    /// The engine now running requests, for `stop`.
    engine: Arc<parking_lot::Mutex<Option<Arc<Engine>>>>,
    /// Cancelled by `quit` or the end of stdin, so that a bot still reconnecting ends too.
    quit: CancellationToken,
}

impl Requests {
    fn new(bot: &str, quit: CancellationToken) -> Requests {
        Requests {
            bot: bot.into(),
            queue: Arc::default(),
            engine: Arc::default(),
            quit,
        }
    }

    fn print(&self, note: impl Serialize) {
        print(Some(&self.bot), note);
    }

    /// Takes one request line for this bot (from stdin, an operator or a viewer).
    fn take(&self, line: &str, cause: &str) {
        let mut words = line.split_whitespace();
        let request = match (words.next(), words.next()) {
            (Some("run"), Some(skill)) => Request::Run {
                skill: skill.to_string(),
                args: words.map(parse_skill_arg).collect(),
            },
            (Some("reload"), None) => Request::Reload {
                cause: cause.to_string(),
            },
            (Some("stop"), all @ (None | Some("all"))) => return self.stop(all.is_some()),
            (Some("quit"), None) => {
                self.quit.cancel();
                Request::Quit
            }
            (None, _) => return,
            _ => {
                return self.print(Note::Invalid {
                    line,
                    expected: EXPECTED,
                });
            }
        };
        self.queue_up(request, line);
    }

    fn queue_up(&self, request: Request, line: &str) {
        if self.queue.push(request).is_err() {
            self.print(Note::Refused {
                line,
                reason: &format!(
                    "{QUEUE} requests are waiting already; send it again once they ran, or `stop all`"
                ),
            });
        }
    }

    /// Stops the running skill; with `all`, every queued run is dropped as well.
    fn stop(&self, all: bool) {
        // Emptied before the running skill is stopped, so the loop cannot start the next one.
        let dropped = if all {
            self.queue.drain_runs()
        } else {
            Vec::new()
        };
        let running = self
            .engine
            .lock()
            .as_ref()
            .is_some_and(|engine| engine.stop());
        self.print(Note::Stopping {
            running,
            queue_dropped: all,
        });
        for skill in &dropped {
            self.print(Note::Dropped {
                skill,
                reason: "stop all",
            });
        }
    }
}

/// Every served bot's requests: a line from stdin, a viewer or SIGHUP goes to the bot it names
/// (`run @NAME ...`, `stop @NAME`), to every bot (`@all`; `reload`, `stop` and `quit` without a
/// name), or to the only one.
#[derive(Clone)]
struct Router {
    bots: Arc<[Requests]>,
}

impl Router {
    fn take(&self, line: &str, cause: &str) {
        let mut words = line.split_whitespace();
        let Some(command) = words.next() else {
            return;
        };
        let rest: Vec<&str> = words.collect();
        let named = rest.first().and_then(|word| word.strip_prefix('@'));
        if named.is_none() && command == "run" && self.bots.len() > 1 {
            return print(
                None,
                Note::Invalid {
                    line,
                    expected: "run @BOT SKILL [ARGS...] or run @all SKILL [ARGS...]: several bots are served",
                },
            );
        }
        let (targets, forwarded): (Vec<&Requests>, String) = match named {
            None => (self.bots.iter().collect(), line.to_string()),
            Some(name) => {
                let forwarded = std::iter::once(command)
                    .chain(rest[1..].iter().copied())
                    .collect::<Vec<_>>()
                    .join(" ");
                let targets = self
                    .bots
                    .iter()
                    .filter(|bot| name == "all" || &*bot.bot == name)
                    .collect();
                (targets, forwarded)
            }
        };
        if targets.is_empty() {
            let names: Vec<&str> = self.bots.iter().map(|bot| &*bot.bot).collect();
            return print(
                None,
                Note::Invalid {
                    line,
                    expected: &format!("@all or a served bot: @{}", names.join(", @")),
                },
            );
        }
        for bot in targets {
            bot.take(&forwarded, cause);
        }
    }
}

/// The connection and what runs on it; replaced whole when the connection is regained.
struct Session {
    bot: Arc<Bot>,
    engine: Arc<Engine>,
    reloader: Reloader,
    /// The operators' chat, read from this connection.
    chat: tokio::task::JoinHandle<()>,
}

impl Drop for Session {
    fn drop(&mut self) {
        self.chat.abort();
        self.bot.disconnect();
    }
}

impl Session {
    fn open(
        bot: Arc<Bot>,
        library: engine::SkillLibrary,
        options: &ServeOptions,
        requests: &Requests,
    ) -> Result<Session, ExecError> {
        let engine = Arc::new(Engine::start(bot.clone(), library)?);
        *requests.engine.lock() = Some(engine.clone());
        let chat = forward_operator_chat(&bot, options, requests.clone());
        Ok(Session {
            reloader: Reloader::new(engine.clone(), options.skills_dirs.clone()),
            bot,
            engine,
            chat,
        })
    }

    fn entity_id(&self) -> i32 {
        self.bot.state().map(|state| state.entity_id).unwrap_or(-1)
    }
}

/// Bots connected at once at the start: a server takes logins one at a time, and 50 at once
/// only queue there.
const CONNECTING_AT_ONCE: usize = 4;

/// Where the served bots play: the address, and the swarm they share.
struct Place {
    address: String,
    swarm: Arc<protocol::Swarm>,
    auth: protocol::Auth,
}

impl Place {
    async fn connect(&self, name: &str) -> Result<Arc<Bot>, ExecError> {
        crate::session::connect_in(&self.address, name, &self.auth, Some(self.swarm.clone())).await
    }
}

pub async fn serve(options: ServeOptions) -> Result<(), ExecError> {
    let names =
        bot_names(&options.username, options.bots, &options.names).map_err(ExecError::Usage)?;
    let library = crate::session::library::load(&options.skills_dirs)?;
    let (_bundled, address) =
        crate::session::start_server(options.server.as_deref(), options.world).await?;
    let place = Arc::new(Place {
        swarm: protocol::Swarm::start(&address)?,
        address,
        auth: options.auth.clone(),
    });
    let skills = library.graph.library.skills.len();
    let quit = CancellationToken::new();
    let router = Router {
        bots: names
            .iter()
            .map(|name| Requests::new(name, quit.clone()))
            .collect(),
    };
    // Connected a few at a time, in order; the engines start as each bot is in.
    let mut sessions = Vec::with_capacity(names.len());
    {
        use futures_util::StreamExt;
        let mut connecting = futures_util::stream::iter(names.iter())
            .map(|name| place.connect(name))
            .buffered(CONNECTING_AT_ONCE);
        for requests in router.bots.iter() {
            let bot = connecting.next().await.expect("one bot per name")?;
            sessions.push(Session::open(bot, library.clone(), &options, requests)?);
        }
    }

    let _watcher = if options.watch {
        let router = router.clone();
        Some(
            crate::commands::reload::watch(&options.skills_dirs, move || {
                router.take("reload", "watch")
            })
            .map_err(ExecError::Watch)?,
        )
    } else {
        None
    };
    if let Some((skill, args)) = &options.rerun {
        for requests in router.bots.iter() {
            let request = Request::Run {
                skill: skill.clone(),
                args: args.clone(),
            };
            requests.queue_up(request, skill);
        }
    }
    // One inspector address for the process; each bot has its own stream there (`?bot=NAME`).
    let first = crate::commands::exec::inspect(
        options.inspect.as_ref(),
        InspectedMode::Serve,
        &names[0],
        &place.address,
        &sessions[0].engine,
        &sessions[0].bot,
    )
    .await?;
    let inspectors: Vec<Option<Arc<Inspector>>> = sessions
        .iter()
        .zip(router.bots.iter())
        .enumerate()
        .map(|(index, (session, requests))| {
            let inspector = first.as_ref().map(|first| {
                if index == 0 {
                    first.clone()
                } else {
                    let inspector = first.for_bot(&requests.bot);
                    inspector.attach(session.engine.clone(), session.bot.clone());
                    inspector
                }
            })?;
            forward_viewers(&inspector, requests.clone());
            Some(Arc::new(inspector))
        })
        .collect();
    forward_stdin(router.clone());
    forward_sighup(router.clone());

    // The first bot's page is the inspector's own; the others name their bot.
    let inspector_url = |index: usize, bot: &str| {
        first.as_ref().map(|first| match index {
            0 => format!("http://{}/", first.address()),
            _ => format!("http://{}/?bot={bot}", first.address()),
        })
    };
    let mut bots = tokio::task::JoinSet::new();
    let served = sessions.into_iter().zip(router.bots.iter()).zip(inspectors);
    for (index, ((session, requests), inspector)) in served.enumerate() {
        requests.print(Note::Ready {
            server: &place.address,
            username: &requests.bot,
            entity_id: session.entity_id(),
            skills,
            watching: options.watch,
            inspector: inspector_url(index, &requests.bot),
        });
        let served = Served {
            place: place.clone(),
            options: options.clone(),
            requests: requests.clone(),
            inspector,
        };
        bots.spawn(async move {
            let result = served.serve(session).await;
            if let Err(err) = &result {
                served.requests.print(Note::Ended {
                    reason: &err.to_string(),
                });
            }
            result
        });
    }
    // Every bot serves until `quit`; one that fails ends alone, and its error is the exit's.
    let mut first_error = None;
    while let Some(ended) = bots.join_next().await {
        if let Ok(Err(err)) = ended {
            first_error.get_or_insert(err);
        }
    }
    first_error.map_or(Ok(()), Err)
}

/// One served bot: its requests taken in order, its connection regained when lost.
struct Served {
    place: Arc<Place>,
    options: ServeOptions,
    requests: Requests,
    /// The inspector, for the bot it follows.
    inspector: Option<Arc<Inspector>>,
}

impl Served {
    async fn serve(&self, mut session: Session) -> Result<(), ExecError> {
        let requests = &self.requests;
        loop {
            let request = tokio::select! {
                request = requests.queue.next() => request,
                // `quit` with nothing left queued: also when the queue was too full to take it.
                () = requests.quit.cancelled(), if requests.queue.is_empty() => break,
                reason = session.bot.disconnected() => {
                    requests.print(Note::Disconnected { reason: &reason });
                    let Some(fresh) = self.reconnect(&session).await? else {
                        break;
                    };
                    session = fresh;
                    continue;
                }
            };
            match request {
                Request::Run { skill, args } => self.run(&session, &skill, args).await?,
                Request::Reload { cause } => {
                    let outcome = session.reloader.reload(&cause).await;
                    report_reload(requests, &outcome, self.inspector.as_deref());
                    if let (ReloadOutcome::Reloaded { .. }, Some((skill, args))) =
                        (&outcome, &self.options.rerun)
                    {
                        self.run(&session, skill, args.clone()).await?;
                    }
                }
                Request::Quit => break,
            }
        }
        Ok(())
    }

    async fn run(
        &self,
        session: &Session,
        skill: &str,
        args: Vec<serde_json::Value>,
    ) -> Result<(), ExecError> {
        let run = session
            .engine
            .run_resolved(skill, args, self.options.time_limit)
            .await?;
        self.requests.print(Note::Run {
            run: &run,
            entity_id: session.entity_id(),
        });
        Ok(())
    }

    /// Connects again, waiting longer after each failure, until it works or `quit` comes; the
    /// new session runs the library the old one had. Requests wait in the queue meanwhile.
    async fn reconnect(&self, old: &Session) -> Result<Option<Session>, ExecError> {
        let requests = &self.requests;
        let started = Instant::now();
        let library = old.engine.library();
        let mut wait = FIRST_BACKOFF;
        for tries in 1.. {
            tokio::select! {
                () = tokio::time::sleep(wait) => {}
                () = requests.quit.cancelled() => return Ok(None),
            }
            wait = (wait * 2).min(MAX_BACKOFF);
            // The address connected to first: a bundled server is not started again.
            let bot = tokio::select! {
                bot = self.place.connect(&requests.bot) => bot,
                () = requests.quit.cancelled() => return Ok(None),
            };
            match bot {
                Ok(bot) => {
                    let session = Session::open(bot, library, &self.options, requests)?;
                    if let Some(inspector) = &self.inspector {
                        inspector.attach(session.engine.clone(), session.bot.clone());
                    }
                    requests.print(Note::Reconnected {
                        tries,
                        seconds: started.elapsed().as_secs_f64(),
                        entity_id: session.entity_id(),
                    });
                    return Ok(Some(session));
                }
                Err(err) => tracing::warn!(
                    "{}: reconnection {tries} failed ({err}); trying again in {:.0} s",
                    requests.bot,
                    wait.as_secs_f64()
                ),
            }
        }
        unreachable!("the reconnection loop ends only by returning")
    }
}

fn report_reload(requests: &Requests, outcome: &ReloadOutcome, inspector: Option<&Inspector>) {
    match outcome {
        ReloadOutcome::ReloadRejected { problems, .. } => tracing::error!(
            "skill reload rejected; the last good library stays active:\n{}",
            problems.join("\n")
        ),
        ReloadOutcome::Reloaded { changed, .. } => {
            tracing::info!("skills reloaded: {}", changed.join(", "))
        }
        ReloadOutcome::Unchanged { .. } => {}
    }
    requests.print(outcome);
    if let Some(inspector) = inspector {
        inspector.publish(&AgentEvent::reload(outcome));
    }
}

/// Viewers' `run` and `reload`, queued with the others.
fn forward_viewers(inspector: &Inspector, requests: Requests) {
    let (viewers, mut asked) = mpsc::channel(QUEUE);
    inspector.take_requests(viewers);
    tokio::spawn(async move {
        while let Some(request) = asked.recv().await {
            match request {
                ViewerRequest::Run { skill, args } => requests.queue_up(
                    Request::Run {
                        skill: skill.clone(),
                        args,
                    },
                    &format!("run {skill}"),
                ),
                ViewerRequest::Reload => requests.queue_up(
                    Request::Reload {
                        cause: "viewer".into(),
                    },
                    "reload",
                ),
            }
        }
    });
}

/// Each stdin line is a request; the end of stdin is `quit`.
fn forward_stdin(requests: Router) {
    tokio::spawn(async move {
        let mut lines = tokio::io::BufReader::new(tokio::io::stdin()).lines();
        while let Ok(Some(line)) = lines.next_line().await {
            requests.take(&line, "stdin");
        }
        requests.take("quit", "stdin");
    });
}

fn forward_sighup(requests: Router) {
    let Ok(mut hangups) = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::hangup())
    else {
        return tracing::warn!("cannot listen for SIGHUP; reload through stdin or chat instead");
    };
    tokio::spawn(async move {
        while hangups.recv().await.is_some() {
            requests.take("reload", "SIGHUP");
        }
    });
}

/// Who may ask in chat: a private message, from an operator's name, that carries the secret.
/// Anything else that looks like a request is ignored and logged.
fn operator_request<'a>(
    line: &'a protocol::ChatLine,
    operators: &[String],
    secret: &str,
) -> Result<Option<&'a str>, String> {
    let Some(rest) = line.message.strip_prefix(CHAT_PREFIX) else {
        return Ok(None);
    };
    let Some(name) = &line.username else {
        return Ok(None);
    };
    let carries_secret =
        rest.split_once(' ').map_or(rest, |(first, _)| first).len() == secret.len() && {
            use subtle::ConstantTimeEq;
            bool::from(rest.as_bytes()[..secret.len()].ct_eq(secret.as_bytes()))
        };
    if !line.whisper {
        return Err(if carries_secret {
            format!("{name} said the operator secret in public chat: change it (--operator-secret)")
        } else {
            format!(
                "ignoring `{}` from {name}: requests come as a private message (/msg BOT odyssey SECRET ...)",
                line.message
            )
        });
    }
    if !operators.contains(name) {
        return Err(format!(
            "ignoring a request from {name}, who is not an operator"
        ));
    }
    if !carries_secret {
        return Err(format!(
            "ignoring a request from {name} without the operator secret (someone else may have joined under the name)"
        ));
    }
    Ok(Some(rest[secret.len()..].trim_start()))
}

/// Operators' requests in private messages to the bot, from this connection's chat.
fn forward_operator_chat(
    bot: &Bot,
    options: &ServeOptions,
    requests: Requests,
) -> tokio::task::JoinHandle<()> {
    let mut chat = bot.subscribe_chat();
    let operators = options.operators.clone();
    let secret = options.operator_secret.clone();
    tokio::spawn(async move {
        let Some(secret) = secret.filter(|_| !operators.is_empty()) else {
            return;
        };
        loop {
            let line = match chat.recv().await {
                Ok(line) => line,
                Err(tokio::sync::broadcast::error::RecvError::Lagged(_)) => continue,
                Err(tokio::sync::broadcast::error::RecvError::Closed) => return,
            };
            match operator_request(&line, &operators, &secret) {
                Ok(Some(request)) => {
                    let name = line.username.as_deref().unwrap_or_default();
                    requests.take(request, &format!("chat from {name}"));
                }
                Ok(None) => {}
                Err(why) => tracing::warn!("{why}"),
            }
        }
    })
}

/// `odyssey serve`'s flags.
#[derive(clap::Args)]
pub struct ServeArgs {
    #[command(flatten)]
    pub connection: Connection,
    #[command(flatten)]
    pub skills: SkillDirs,
    /// Reload the skills when their files change (SIGHUP and `reload` always do).
    #[arg(long)]
    pub watch: bool,
    /// A player whose requests the bot obeys when they come as a private message carrying
    /// the operator secret (`/msg BOT odyssey SECRET run ...`); repeat for several.
    #[arg(long = "operator", requires = "operator_secret")]
    pub operators: Vec<String>,
    /// What an operator's private message must carry: on a server in offline mode anyone
    /// may join under an operator's name, so the name alone is not trusted.
    #[arg(long, value_name = "SECRET", value_parser = operator_secret)]
    pub operator_secret: Option<String>,
    /// Seconds one request may run, prerequisites included.
    #[arg(long, value_parser = duration, allow_hyphen_values = true, default_value_t = 600.0)]
    pub timeout: f64,
    /// Bots to serve in this one process, sharing one azalea swarm and the parsed library:
    /// named --username followed by 1..N (with 1, --username alone). Requests then name
    /// their bot: `run @NAME SKILL`, `run @all SKILL`.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..=1000))]
    pub bots: u16,
    /// A bot to serve by name, in place of --username and --bots; repeat for several (`bots`
    /// in the config file, `$ODYSSEY_BOTS` as a,b,c).
    #[arg(long = "bot", value_name = "NAME", conflicts_with = "bots")]
    pub bot_names: Vec<String>,
    #[command(flatten)]
    pub inspect: InspectArgs,
}

impl ServeArgs {
    pub fn run(self, runtime: &tokio::runtime::Runtime) -> std::process::ExitCode {
        let Some(inspect) = inspect_options(self.inspect) else {
            return std::process::ExitCode::from(2);
        };
        let options = ServeOptions {
            watch: self.watch,
            operators: self.operators,
            operator_secret: self.operator_secret,
            inspect,
            bots: usize::from(self.bots),
            names: self.bot_names,
            ..self.connection.serve_options(self.skills, self.timeout)
        };
        serve_exit(runtime.block_on(serve(options)))
    }
}

#[cfg(test)]
mod tests {
    use super::{bot_names, operator_request};

    #[test]
    fn bots_are_named_from_the_username_or_one_by_one() {
        assert_eq!(bot_names("crew", 1, &[]).unwrap(), ["crew"]);
        assert_eq!(
            bot_names("crew", 3, &[]).unwrap(),
            ["crew1", "crew2", "crew3"]
        );
        let given = ["ann".to_string(), "bob".to_string()];
        assert_eq!(bot_names("crew", 1, &given).unwrap(), given);
        assert!(
            bot_names("a_long_stem_name", 2, &[])
                .unwrap_err()
                .contains("longer than")
        );
        let twice = ["ann".to_string(), "ann".to_string()];
        assert!(
            bot_names("crew", 1, &twice)
                .unwrap_err()
                .contains("given twice")
        );
    }
    use proptest::prelude::*;
    use protocol::ChatLine;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 5000, failure_persistence: None, ..ProptestConfig::default() })]

        /// Any chat line: a request only from an operator's private message with the secret.
        #[test]
        fn any_chat_line_is_a_request_only_with_name_secret_and_privacy(
            name in prop_oneof![Just("boss".to_string()), "[a-zA-Z0-9_]{1,16}"],
            message in prop_oneof![
                any::<String>(),
                "odyssey (s3cret)?[ -~\u{e9}\u{1F600}]{0,20}",
                Just("odyssey s3cret".to_string()),
                Just("odyssey s3cret\u{e9}".to_string()),
            ],
            whisper in any::<bool>(),
        ) {
            let line = ChatLine { username: Some(name.clone()), message: message.clone(), whisper };
            if let Ok(Some(request)) = operator_request(&line, &["boss".to_string()], "s3cret") {
                prop_assert!(whisper && name == "boss");
                prop_assert!(message.starts_with("odyssey s3cret") && message.ends_with(request));
            }
        }
    }

    fn line(name: &str, message: &str, whisper: bool) -> ChatLine {
        ChatLine {
            username: Some(name.into()),
            message: message.into(),
            whisper,
        }
    }

    #[test]
    fn only_an_operator_s_private_message_with_the_secret_is_a_request() {
        let operators = ["boss".to_string()];
        let ask = |line: ChatLine| {
            operator_request(&line, &operators, "s3cret").map(|r| r.map(str::to_string))
        };
        assert_eq!(
            ask(line("boss", "odyssey s3cret run dig 3", true)),
            Ok(Some("run dig 3".into()))
        );
        assert_eq!(
            ask(line("boss", "odyssey s3cret reload", true)),
            Ok(Some("reload".into()))
        );
        assert_eq!(ask(line("boss", "hello", true)), Ok(None), "not a request");
        let refused = |line: ChatLine| ask(line).unwrap_err();
        assert!(
            refused(line("boss", "odyssey run dig", true)).contains("without the operator secret")
        );
        assert!(
            refused(line("boss", "odyssey s3cretx run dig", true))
                .contains("without the operator secret")
        );
        assert!(
            refused(line("boss", "odyssey s3cre", true)).contains("without the operator secret")
        );
        assert!(
            refused(line("mallory", "odyssey s3cret run dig", true)).contains("not an operator")
        );
        assert!(refused(line("boss", "odyssey run dig", false)).contains("private message"));
        assert!(refused(line("boss", "odyssey s3cret run dig", false)).contains("change it"));
    }
}
