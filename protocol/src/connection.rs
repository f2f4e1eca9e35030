//! Connecting an account (offline, or Microsoft through `account`), tracking whether the
//! connection is alive, disconnecting.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use azalea::account::Account;
use azalea::events::LocalPlayerEvents;
use azalea::join::{ConnectOpts, StartJoinServerEvent};
use azalea::protocol::address::ResolvableAddr;
use azalea::{Client, Event};
use tokio::sync::{mpsc, watch};

use crate::events::BotEvent;
use crate::{ProtocolError, Swarm};

/// How many chunks around the bot's own must be loaded before `connect` returns.
const NEARBY_CHUNKS: i32 = 2;
/// How many ticks the server may take to show the effect of an action (one second).
pub(crate) const CONFIRM_TICKS: u32 = 20;
/// How long the server may take to accept the TCP connection.
const TCP_TIMEOUT: Duration = Duration::from_secs(10);
/// The most `connect` waits for them after spawning.
const CHUNK_WAIT: Duration = Duration::from_secs(5);

/// Where and as whom to connect.
#[derive(Clone, Debug)]
pub struct ConnectOptions {
    /// `host:port`.
    pub address: String,
    /// The offline-mode username, or the Microsoft account's e-mail.
    pub username: String,
    pub auth: crate::account::Auth,
    /// How long to wait from connecting to standing in a loaded chunk.
    pub spawn_timeout: Duration,
    /// How long the server may send nothing before the connection is taken for dead.
    /// Servers send a keep-alive every 15 s; the vanilla client gives up after 30 s.
    pub silence_timeout: Duration,
    /// The swarm to join, shared with other bots; `None` starts one for this bot alone.
    pub swarm: Option<Arc<Swarm>>,
}

impl ConnectOptions {
    pub fn new(address: impl Into<String>, username: impl Into<String>) -> Self {
        ConnectOptions {
            address: address.into(),
            username: username.into(),
            auth: crate::account::Auth::Offline,
            spawn_timeout: Duration::from_secs(30),
            silence_timeout: Duration::from_secs(30),
            swarm: None,
        }
    }
}

/// The connection's life as the event loop sees it.
#[derive(Clone, Debug, Default)]
struct LinkState {
    spawned: bool,
    /// Why the connection ended, once it has.
    lost: Option<String>,
}

/// A bot connected to a server. Its methods are safe to call from any thread; the azalea
/// client runs on its swarm's thread.
pub struct Bot {
    pub(crate) client: Client,
    address: String,
    username: String,
    link: watch::Receiver<LinkState>,
    pub(crate) events: Arc<crate::events::EventHub>,
    /// The container window the bot has open, if any (closed when dropped).
    pub(crate) open_window: Mutex<Option<azalea::container::ContainerHandle>>,
    /// What each container the bot opened held when it was last open, by position.
    pub(crate) seen_containers: Mutex<crate::containers::SeenContainers>,
    closed: std::sync::atomic::AtomicBool,
    /// The task reading this bot's events on the swarm's thread.
    event_loop: tokio::task::AbortHandle,
    /// Held so that the ECS runs while the bot lives (the last bot of a swarm stops it).
    swarm: Arc<Swarm>,
}

impl Bot {
    /// Connects (offline, or with the Microsoft account `opts.auth` names) and waits until the
    /// bot has spawned, in `opts.swarm` or in a swarm of its own.
    pub async fn connect(opts: ConnectOptions) -> Result<Bot, ProtocolError> {
        // azalea reports a refused connection only through an event it may send before anyone
        // listens; a plain TCP connect first gives the clear error at once.
        tokio::time::timeout(
            TCP_TIMEOUT,
            tokio::net::TcpStream::connect(opts.address.as_str()),
        )
        .await
        .map_err(|_| connect_error(&opts.address, format!("no answer within {TCP_TIMEOUT:?}")))?
        .map_err(|err| connect_error(&opts.address, err))?;
        let account = match &opts.auth {
            crate::account::Auth::Offline => Account::offline(&opts.username),
            crate::account::Auth::Microsoft { cache_file } => {
                crate::account::microsoft(&opts.username, cache_file).await?
            }
        };
        let username = account.username().to_string();
        let swarm = match &opts.swarm {
            Some(swarm) => swarm.clone(),
            None => Swarm::start(&opts.address)?,
        };
        let (link_tx, mut link) = watch::channel(LinkState::default());
        let events = Arc::new(crate::events::EventHub::default());
        let (client, client_events) = join(&swarm, account, &opts.address).await?;
        let event_loop = swarm.runtime.spawn(read_events(
            client.clone(),
            client_events,
            opts.silence_timeout,
            link_tx,
            events.clone(),
        ));
        let bot = Bot {
            client,
            address: opts.address.clone(),
            username,
            link: link.clone(),
            events,
            open_window: Mutex::new(None),
            seen_containers: Default::default(),
            closed: Default::default(),
            event_loop: event_loop.abort_handle(),
            swarm,
        };
        let failure = match tokio::time::timeout(
            opts.spawn_timeout,
            link.wait_for(|state| state.spawned || state.lost.is_some()),
        )
        .await
        {
            Err(_) => Some(ProtocolError::SpawnTimeout {
                address: opts.address.clone(),
                timeout: opts.spawn_timeout,
            }),
            Ok(Err(_)) => Some(connect_error(&opts.address, "the client stopped")),
            Ok(Ok(state)) => state
                .lost
                .clone()
                .map(|reason| connect_error(&opts.address, reason)),
        };
        if let Some(err) = failure {
            // Dropping the bot disconnects it.
            return Err(err);
        }
        bot.wait_for_nearby_chunks(opts.spawn_timeout.min(CHUNK_WAIT))
            .await;
        Ok(bot)
    }

    /// Spawning needs only the bot's own chunk; skills expect to see around them, so give
    /// the server a moment to send the chunks next to it (servers with a smaller view
    /// distance send fewer: then this just waits out `limit`).
    async fn wait_for_nearby_chunks(&self, limit: Duration) {
        let started = std::time::Instant::now();
        while started.elapsed() < limit && self.is_connected() {
            let Ok(centre) = self.position().map(crate::BlockPos::from) else {
                return;
            };
            let Ok(world) = self.shared_world() else {
                return;
            };
            let loaded = {
                let world = world.read();
                let blocks = f64::from(NEARBY_CHUNKS * 16);
                crate::world::chunks_around(centre, blocks)
                    .all(|pos| world.chunks.get(&pos).is_some())
            };
            if loaded {
                return;
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    }

    pub fn address(&self) -> &str {
        &self.address
    }

    pub fn username(&self) -> &str {
        &self.username
    }

    /// The entity id the server gave the bot: it changes only when the bot reconnects.
    pub fn entity_id(&self) -> Result<i32, ProtocolError> {
        self.ensure_connected()?;
        self.client
            .get_component::<azalea::core::entity_id::MinecraftEntityId>()
            .map(|id| id.0)
            .ok_or_else(|| self.lost("the bot has no entity"))
    }

    /// Whether the connection is still up.
    pub fn is_connected(&self) -> bool {
        self.link.borrow().lost.is_none()
    }

    /// Waits until the connection ends, and says why.
    pub async fn disconnected(&self) -> String {
        let mut link = self.link.clone();
        match link.wait_for(|state| state.lost.is_some()).await {
            Ok(state) => state.lost.clone().unwrap_or_default(),
            Err(_) => "the client thread stopped".to_string(),
        }
    }

    /// Fails with the reason the connection ended, if it has.
    pub fn ensure_connected(&self) -> Result<(), ProtocolError> {
        match &self.link.borrow().lost {
            Some(reason) => Err(self.lost(reason)),
            None => Ok(()),
        }
    }

    pub(crate) fn lost(&self, reason: impl std::fmt::Display) -> ProtocolError {
        ProtocolError::Disconnected {
            address: self.address.clone(),
            reason: reason.to_string(),
        }
    }

    /// Waits for `ticks` game ticks (a twentieth of a second each on a healthy server). Its
    /// swarm runs every tick meanwhile, resting bots or not.
    pub async fn wait_ticks(&self, ticks: u32) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        let _awaited = self.swarm.pace.awaiting_ticks();
        self.client.wait_ticks(ticks as usize).await;
        self.ensure_connected()
    }

    /// Waits a tick at a time, up to [`CONFIRM_TICKS`], until `check` sees what the server was
    /// asked to do (an item moved, a block placed) and returns what it saw; `None` when the
    /// server never showed it.
    pub(crate) async fn until_server_shows<T>(
        &self,
        mut check: impl FnMut() -> Result<Option<T>, ProtocolError>,
    ) -> Result<Option<T>, ProtocolError> {
        for _ in 0..CONFIRM_TICKS {
            self.wait_ticks(1).await?;
            if let Some(seen) = check()? {
                return Ok(Some(seen));
            }
        }
        Ok(None)
    }

    /// Says that a skill starts (`true`) or stops acting through this bot, each start matched
    /// by a stop: while one acts, its swarm reads packets and takes up commands at azalea's
    /// pace; while none do, once a game tick, and while all its bots stand still when one of
    /// their sockets has something to read, with a tick only when what they read can move
    /// them (`swarm::Pace`).
    pub fn acting(&self, acting: bool) {
        self.swarm.pace.acting(acting);
    }

    /// Leaves the server. The other bots of its swarm stay; a swarm of its own stops once
    /// the bot is dropped.
    pub fn disconnect(&self) {
        if self.closed.swap(true, std::sync::atomic::Ordering::SeqCst) {
            return;
        }
        if self.is_connected() {
            self.client.disconnect();
            self.swarm.pace.wake();
        }
        self.event_loop.abort();
        self.events.close();
    }
}

impl Drop for Bot {
    fn drop(&mut self) {
        self.disconnect();
    }
}

fn connect_error(address: &str, reason: impl std::fmt::Display) -> ProtocolError {
    ProtocolError::Connect {
        address: address.to_string(),
        reason: reason.to_string(),
    }
}

/// Asks the swarm's ECS to join `address` as `account` (what `Client::join` does on an ECS of
/// its own), with this bot's events sent to the returned receiver.
async fn join(
    swarm: &Swarm,
    account: Account,
    address: &str,
) -> Result<(Client, mpsc::UnboundedReceiver<Event>), ProtocolError> {
    let resolved = address
        .resolve()
        .await
        .map_err(|err| connect_error(address, err))?;
    if swarm.has_connected(&account) {
        return Err(connect_error(
            address,
            format!("{} is connected already", account.username()),
        ));
    }
    let (entity_tx, mut entity_rx) = mpsc::unbounded_channel();
    swarm.ecs.write().write_message(StartJoinServerEvent {
        account,
        connect_opts: ConnectOpts {
            address: resolved,
            server_proxy: None,
            sessionserver_proxy: None,
        },
        start_join_callback_tx: Some(entity_tx),
    });
    swarm.pace.wake();
    let entity = entity_rx
        .recv()
        .await
        .ok_or_else(|| connect_error(address, "the client stopped"))?;
    let (events_tx, events_rx) = mpsc::unbounded_channel();
    swarm
        .ecs
        .write()
        .entity_mut(entity)
        .insert(LocalPlayerEvents(events_tx));
    Ok((Client::new(entity, swarm.ecs.clone()), events_rx))
}

/// Turns one bot's azalea events into odyssey's, and keeps the connection's state, until the
/// bot is dropped or the client stops.
async fn read_events(
    handle: Client,
    mut client_events: mpsc::UnboundedReceiver<Event>,
    silence: Duration,
    link_tx: watch::Sender<LinkState>,
    events: Arc<crate::events::EventHub>,
) {
    // azalea waits for ever on a server that stops sending (a dead route, a hung
    // process): without word from it for `silence`, the connection is over. One timer, moved
    // on only when it rings: a timer a second for each bot woke a swarm's thread as many
    // times a second as it has bots, most of an idle swarm's wake-ups.
    let mut last_heard = std::time::Instant::now();
    let deadline = tokio::time::sleep(silence);
    tokio::pin!(deadline);
    loop {
        let event = tokio::select! {
            event = client_events.recv() => match event {
                Some(event) => event,
                None => break,
            },
            _ = &mut deadline => {
                let now = std::time::Instant::now();
                let quiet_until = last_heard + silence;
                if quiet_until > now {
                    deadline.as_mut().reset(quiet_until.into());
                    continue;
                }
                if link_tx.borrow().lost.is_none() {
                    let reason = format!(
                        "the server sent nothing for {:.0} s",
                        silence.as_secs_f64()
                    );
                    events.push(BotEvent::End { reason: reason.clone() });
                    link_tx.send_modify(|state| {
                        state.lost.get_or_insert(reason);
                    });
                    handle.disconnect();
                }
                deadline.as_mut().reset((now + silence).into());
                continue;
            }
        };
        // Only what the server sent: azalea's own ticks come whether it speaks or not.
        if matches!(
            event,
            Event::Packet(_) | Event::Chat(_) | Event::Spawn | Event::Death(_)
        ) {
            last_heard = std::time::Instant::now();
        }
        match event {
            Event::Spawn => {
                link_tx.send_modify(|state| state.spawned = true);
                events.push(BotEvent::Spawn);
            }
            Event::Chat(message) => {
                let event = match crate::chat::whisper(&message.message().to_string()) {
                    Some((username, text)) => BotEvent::Chat {
                        username: Some(username),
                        message: text,
                        whisper: true,
                    },
                    None => {
                        let (username, text) = crate::chat::sender_and_text(&message);
                        BotEvent::Chat {
                            username,
                            message: text,
                            whisper: false,
                        }
                    }
                };
                events.push(event);
            }
            Event::Death(_) => events.push(BotEvent::Death),
            Event::Packet(packet) => events.on_packet(&packet),
            Event::ConnectionFailed(err) => {
                link_tx.send_modify(|state| state.lost = Some(err.to_string()));
            }
            Event::Disconnect(reason) => {
                let reason = reason
                    .map(|text| format!("disconnected: {text}"))
                    .unwrap_or_else(|| "the server closed the connection".to_string());
                events.push(BotEvent::End {
                    reason: reason.clone(),
                });
                link_tx.send_modify(|state| {
                    state.lost.get_or_insert(reason);
                });
            }
            _ => {}
        }
    }
    link_tx.send_modify(|state| {
        state
            .lost
            .get_or_insert_with(|| "the client stopped".to_string());
    });
    events.close();
}
