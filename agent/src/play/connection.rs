//! The bot and the engine a run plays with, who watches them, and regaining them with
//! backoff when the connection is lost.

use std::sync::Arc;
use std::time::{Duration, Instant};

use engine::{Engine, SkillLibrary};
use protocol::Bot;

use crate::commands::exec::ExecError;
use crate::inspector::{AgentEvent, Inspector};
use crate::play::RunOptions;
use crate::play::observation::{Observation, Observer};
use crate::play::trace::{Line, Trace};

/// The longest wait between reconnection attempts.
const MAX_BACKOFF: Duration = Duration::from_secs(30);

/// The bot and the engine driving it; made again after a lost connection.
pub(super) struct Session {
    pub bot: Arc<Bot>,
    pub engine: Arc<Engine>,
}

impl Session {
    /// The engine on `bot`, with the observer and the inspector watching it.
    pub fn new(
        bot: Arc<Bot>,
        library: SkillLibrary,
        watchers: &Watchers,
    ) -> Result<Session, ExecError> {
        let engine = Arc::new(Engine::start(bot.clone(), library)?);
        watchers.observer.attach(&bot);
        if let Some(inspector) = &watchers.inspector {
            inspector.attach(engine.clone(), bot.clone());
        }
        Ok(Session { bot, engine })
    }

    async fn open(
        address: &str,
        options: &RunOptions,
        library: SkillLibrary,
        watchers: &Watchers,
    ) -> Result<Session, ExecError> {
        let bot =
            crate::session::connect_in(address, &options.username, &options.auth, None).await?;
        Session::new(bot, library, watchers)
    }
}

/// Who watches each session: the observer, and the live inspector when there is one.
pub(super) struct Watchers {
    pub observer: Observer,
    pub inspector: Option<Inspector>,
}

impl Watchers {
    pub fn publish(&self, event: &AgentEvent) {
        if let Some(inspector) = &self.inspector {
            inspector.publish(event);
        }
    }
}

/// What a lost connection updates: the trace, the reconnection count and the deaths tally.
pub(super) struct Lost<'a> {
    pub trace: &'a mut Trace,
    pub reconnects: &'a mut u32,
    pub deaths: &'a mut u32,
}

/// Observes the bot; when its connection is gone, connects again with backoff first.
/// `Err` is why the run must end.
pub(super) async fn observe_or_reconnect(
    session: &mut Session,
    watchers: &Watchers,
    address: &str,
    options: &RunOptions,
    iteration: usize,
    Lost {
        trace,
        reconnects,
        deaths,
    }: Lost<'_>,
) -> Result<Observation, String> {
    let observer = &watchers.observer;
    match observer.observe(&session.bot) {
        Ok(observation) => return Ok(observation),
        Err(err) if session.bot.is_connected() => {
            return Err(format!("cannot observe the bot: {err}"));
        }
        Err(err) => {
            crate::cli::progress::say(&format!(
                "iteration {iteration}: the connection is lost ({err}); reconnecting"
            ));
            trace.write(&Line::Disconnected {
                iteration,
                reason: err.to_string(),
            });
        }
    }
    let started = Instant::now();
    let mut wait = options.reconnect_backoff;
    let mut last_error = String::new();
    for tries in 1..=options.reconnect_tries {
        tokio::time::sleep(wait).await;
        wait = (wait * 2).min(MAX_BACKOFF);
        match Session::open(address, options, session.engine.library(), watchers).await {
            Ok(fresh) => {
                *deaths += session.bot.deaths();
                *session = fresh;
                *reconnects += 1;
                crate::cli::progress::say(&format!(
                    "iteration {iteration}: reconnected after {tries} tries"
                ));
                trace.write(&Line::Reconnected {
                    iteration,
                    tries,
                    seconds: started.elapsed().as_secs_f64(),
                });
                return observer
                    .observe(&session.bot)
                    .map_err(|err| format!("cannot observe the bot: {err}"));
            }
            Err(err) => {
                tracing::warn!("reconnection {tries} of {}: {err}", options.reconnect_tries);
                last_error = err.to_string();
            }
        }
    }
    Err(format!(
        "the server at {address} went away and {} reconnection tries failed; the last: {last_error}",
        options.reconnect_tries
    ))
}
