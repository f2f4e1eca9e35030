//! Bots that share one azalea ECS, as azalea's own swarm does: one thread ticks every bot, and
//! bots in the same world share its chunks and entities instead of each keeping a copy. Every
//! bot is in a swarm: `Bot::connect` without one starts a swarm of its own.
//!
//! The swarm runs azalea's schedules itself, at azalea's pace while a bot runs a skill, at the
//! game's (one frame a tick) while all of them wait, and slower still while they wait standing
//! still: see [`Pace`].

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use azalea::app::{App, AppExit};
use azalea::auto_reconnect::AutoReconnectDelay;
use azalea::connection::RawConnection;
use azalea::core::entity_id::MinecraftEntityId;
use azalea::ecs::message::{MessageCursor, Messages};
use azalea::ecs::query::{Has, QueryState, With};
use azalea::ecs::schedule::{ExecutorKind, InternedScheduleLabel, Schedules};
use azalea::ecs::world::World;
use azalea::entity::{Jumping, Physics};
use azalea::join::CreateConnectionTask;
use azalea::mining::Mining;
use azalea::packet::game::ReceiveGamePacketEvent;
use azalea::pathfinder::ExecutingPath;
use azalea::physics::local_player::{PhysicsState, WalkDirection};
use azalea::prelude::GameTick;
use azalea::protocol::packets::game::ClientboundGamePacket;
use parking_lot::{Mutex, RwLock};
use tokio::sync::Notify;

use crate::ProtocolError;
use crate::sockets::Sockets;

/// One azalea ECS and the thread that runs it. The bots in it hold it; when the last holder
/// lets go, the ECS stops and its thread ends.
pub struct Swarm {
    pub(crate) ecs: Arc<RwLock<World>>,
    /// The ECS thread's runtime: each bot's event loop runs there, so a bot keeps reading its
    /// events whatever runtime (or none) connected it.
    pub(crate) runtime: tokio::runtime::Handle,
    pub(crate) pace: Arc<Pace>,
}

impl Swarm {
    /// Starts the ECS on a thread of its own, for bots that will connect to `address` (the
    /// name its thread and errors carry; bots may connect elsewhere).
    pub fn start(address: &str) -> Result<Arc<Swarm>, ProtocolError> {
        let error = |reason: String| ProtocolError::Connect {
            address: address.to_string(),
            reason: format!("cannot start the client: {reason}"),
        };
        let (started_tx, started_rx) = std::sync::mpsc::sync_channel(1);
        let pace = Arc::new(Pace::default());
        let thread_pace = pace.clone();
        std::thread::Builder::new()
            .name(format!("azalea {address}"))
            .spawn(move || run_ecs(started_tx, thread_pace))
            .map_err(|err| error(err.to_string()))?;
        let (ecs, runtime) = started_rx
            .recv()
            .map_err(|_| error("the ECS thread stopped".to_string()))?
            .map_err(error)?;
        Ok(Arc::new(Swarm { ecs, runtime, pace }))
    }
}

/// How fast the swarm runs azalea's `Update` schedule, where packets are read and commands
/// (walk, dig, a path found) are taken up, and its `GameTick` (physics, and what the server
/// hears each tick: a tick-end packet from every bot). azalea's loop aims at 60 frames a second
/// and runs about 112 (see [`run_schedules`]), with a tick every 50 ms.
///
/// While any bot of the swarm acts (a skill runs on it, or did less than [`Pace::SETTLE`]
/// ago), the schedules run by azalea's rule, so skills see the client exactly as azalea drives
/// it. While all wait, `Update` runs once a tick, just before `GameTick`: packets are still
/// read 20 times a second, as often as the server sends its ticks.
///
/// While all wait and every bot stands still on the ground (no speed, no input, no path, no
/// digging, out of water and lava, none still joining: [`all_at_rest`]), a tick changes
/// nothing a client keeps. `Update` runs when a bot's socket has something to read or closes
/// ([`Sockets`]), at most once a [`Pace::REST_FRAME`] (every one where the sockets cannot be
/// watched), and `GameTick` only after a frame that read what can set a bot at rest moving
/// ([`stirs`]: a block changed, a chunk loaded or dropped, a push, a teleport, an effect or
/// attribute of the bot's own), and otherwise once every [`Pace::REST_TICK`], for what that
/// list leaves out (a boat moving under a bot). A bot that a tick finds moving ticks 20 times
/// a second until it stands still again. A tick that something waits for
/// ([`Pace::awaiting_ticks`]) always runs. The server hears less than from a vanilla client
/// meanwhile: a tick-end packet every few seconds instead of 20 a second, the position
/// reminder every 100 s instead of every second; neither is required of a client.
#[derive(Default)]
pub(crate) struct Pace {
    /// Skills acting now, and when the last one stopped.
    acting: Mutex<(usize, Option<Instant>)>,
    /// Calls waiting for game ticks now (`Bot::wait_ticks`): while any waits, no tick is left
    /// out.
    tick_waiters: AtomicUsize,
    woken: Notify,
}

impl Pace {
    /// How long after its last skill ended a swarm keeps azalea's pace: a bot can still be
    /// falling or have a path's last step to take.
    const SETTLE: Duration = Duration::from_secs(2);
    /// azalea's: the least time from one frame's start to the next one's, by its rule.
    const FRAME: Duration = Duration::from_micros(1_000_000 / 60);
    const TICK: Duration = Duration::from_millis(50);
    /// The least time between two frames (packets read, commands taken up) while every bot
    /// waits at rest, and how often they run where no socket is watched. What a frame reads
    /// while they rest is a server's news for bots that do nothing with it: a chat line
    /// addressed to one, a keep-alive to answer; both can wait a quarter of a second, and what
    /// 50 bots hear meanwhile (about 40 packets) is read in one frame. A skill that starts
    /// does not wait for the frame. `REST_TICK`: how often a tick runs at rest unstirred.
    const REST_FRAME: Duration = Duration::from_millis(250);
    const REST_TICK: Duration = Duration::from_secs(5);

    /// A bot of the swarm starts (`true`) or stops acting.
    pub(crate) fn acting(&self, acting: bool) {
        let (count, last) = &mut *self.acting.lock();
        if acting {
            *count += 1;
            self.woken.notify_one();
        } else {
            *count -= 1;
            *last = Some(Instant::now());
        }
    }

    /// Something outside the frames asked for what a frame does (a bot to join or to leave, the
    /// swarm to stop): a resting swarm runs its next frame now, not when a socket next has
    /// something to read.
    pub(crate) fn wake(&self) {
        self.woken.notify_one();
    }

    fn busy(&self) -> bool {
        let (count, last) = *self.acting.lock();
        count > 0 || last.is_some_and(|at| at.elapsed() < Self::SETTLE)
    }

    /// Holds every tick of the swarm in place while the guard lives (a wait for ticks, ended
    /// or dropped half-way).
    pub(crate) fn awaiting_ticks(&self) -> TickWait<'_> {
        self.tick_waiters.fetch_add(1, Ordering::SeqCst);
        // Resting bots wait a rest frame for the next tick; a wait does not.
        self.woken.notify_one();
        TickWait(self)
    }

    fn ticks_awaited(&self) -> bool {
        self.tick_waiters.load(Ordering::SeqCst) > 0
    }
}

/// See [`Pace::awaiting_ticks`].
pub(crate) struct TickWait<'a>(&'a Pace);

impl Drop for TickWait<'_> {
    fn drop(&mut self) {
        self.0.tick_waiters.fetch_sub(1, Ordering::SeqCst);
    }
}

impl Swarm {
    /// Whether `account` has a live connection in this swarm already (joining it again would
    /// hand back the same client).
    pub(crate) fn has_connected(&self, account: &azalea::account::Account) -> bool {
        let ecs = self.ecs.read();
        ecs.get_resource::<azalea::entity::indexing::EntityUuidIndex>()
            .and_then(|index| index.get(&account.uuid()))
            .and_then(|entity| ecs.get::<azalea::connection::RawConnection>(entity))
            .is_some_and(|connection| connection.is_alive())
    }
}

impl std::fmt::Debug for Swarm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Swarm").finish_non_exhaustive()
    }
}

impl Drop for Swarm {
    fn drop(&mut self) {
        self.ecs.write().write_message(AppExit::Success);
        self.pace.wake();
    }
}

type Started = Result<(Arc<RwLock<World>>, tokio::runtime::Handle), String>;

/// The ECS thread: azalea's plugins (those `Client::join` installs) on a LocalSet, until the
/// swarm is dropped.
fn run_ecs(started: std::sync::mpsc::SyncSender<Started>, pace: Arc<Pace>) {
    let runtime = match tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
    {
        Ok(runtime) => runtime,
        Err(err) => {
            let _ = started.send(Err(format!("no runtime: {err}")));
            return;
        }
    };
    let local = tokio::task::LocalSet::new();
    local.block_on(&runtime, async {
        let mut app = App::new();
        app.add_plugins((
            azalea::DefaultPlugins,
            azalea::bot::DefaultBotPlugins,
            azalea::swarm::DefaultSwarmPlugins,
        ));
        Sockets::install(&mut app);
        let main = app.main_mut();
        let Some(update) = main.update_schedule else {
            let _ = started.send(Err("azalea's app has no update schedule".to_string()));
            return;
        };
        // azalea's runner finishes the plugins and takes the world out of the app; the loop it
        // hands back to start is left unstarted: `run_schedules` runs the schedules instead.
        let (ecs, _azalea_loop, _) = azalea::start_ecs_runner(main);
        // A bot framework reports a lost connection; reconnecting is the caller's decision.
        ecs.write().remove_resource::<AutoReconnectDelay>();
        run_systems_on_this_thread(&mut ecs.write());
        let _ = started.send(Ok((ecs.clone(), tokio::runtime::Handle::current())));
        run_schedules(&ecs, update, &pace).await;
    });
}

/// azalea's schedule loop (its `run_schedule_loop`) at the swarm's [`Pace`], until the swarm
/// is dropped.
async fn run_schedules(ecs: &RwLock<World>, update: InternedScheduleLabel, pace: &Pace) {
    let mut last_frame: Option<Instant> = None;
    let mut last_tick: Option<Instant> = None;
    // Whether a tick that was due was left out for the bots' rest: the next one that runs
    // starts the 50 ms rhythm again from its own time.
    let mut rested = false;
    let mut bots = QueryState::<BotAtRest, With<RawConnection>>::new(&mut ecs.write());
    // What the frames read, and whether any of it since the last tick can move a bot at rest.
    let mut packets = MessageCursor::<ReceiveGamePacketEvent>::default();
    let mut stirred = false;
    // Bots whose connection is still being made: no socket of theirs wakes a resting swarm
    // when it is, so the swarm does not rest meanwhile.
    let mut joining = QueryState::<(), With<CreateConnectionTask>>::new(&mut ecs.write());
    // The bots' sockets, where the ECS watches them, and whether the rest frames wait for one
    // of them to have something to read (every connected bot's is watched).
    let sockets = ecs.read().get_resource::<Sockets>().cloned();
    let mut on_sockets = false;
    loop {
        let now = Instant::now();
        let busy = pace.busy();
        match (last_frame, last_tick) {
            // Waiting: the next tick, or while the bots rest the next rest frame; sooner when
            // a skill starts.
            (Some(_), Some(last_tick)) if !busy => {
                let next = if rested {
                    now + Pace::REST_FRAME
                } else {
                    last_tick + Pace::TICK
                };
                let woken = tokio::select! {
                    _ = tokio::time::sleep_until(next.into()) => false,
                    _ = pace.woken.notified() => true,
                };
                // At rest, a quarter of a second at least between frames (a burst of packets
                // is read at once), and then none until a socket has something to read or the
                // rest tick is due.
                if let Some(sockets) = sockets.as_ref().filter(|_| rested && on_sockets && !woken) {
                    tokio::select! {
                        _ = sockets.readable() => {}
                        _ = tokio::time::sleep_until((last_tick + Pace::REST_TICK).into()) => {}
                        _ = pace.woken.notified() => {}
                    }
                }
            }
            // Acting: azalea's rule to the letter. A frame waits until FRAME has passed since
            // the one before it began to wait (not since it ran), so a frame that slept is
            // followed at once by one that does not: `Update` runs about 112 times a second
            // (the unit test below counts them), not 60, and that is what the skills were
            // written and measured against.
            (Some(last_frame), _) => {
                let elapsed = now.duration_since(last_frame);
                if elapsed < Pace::FRAME {
                    tokio::time::sleep(Pace::FRAME - elapsed).await;
                }
            }
            (None, _) => {}
        }
        last_frame = Some(now);

        let mut ecs = ecs.write();
        ecs.run_schedule(update);
        stirred |= stirring_read(&mut packets, &ecs);
        let due = last_tick.is_none_or(|last_tick| last_tick.elapsed() >= Pace::TICK);
        let rest = due
            && !pace.busy()
            && !pace.ticks_awaited()
            && !stirred
            && last_tick.is_some_and(|last_tick| last_tick.elapsed() < Pace::REST_TICK)
            && joining.iter(&ecs).next().is_none()
            && all_at_rest(&mut bots, &ecs);
        if rest {
            rested = true;
            on_sockets = sockets
                .as_ref()
                .is_some_and(|sockets| sockets.watch_all(bots.iter(&ecs).count()));
        } else if due {
            // Ticks keep their 50 ms rhythm; more than ten behind, or after a rest, it starts
            // again from now (azalea's rule too: a burst of catch-up ticks would move the bots
            // in jumps).
            last_tick = Some(match last_tick {
                Some(last_tick)
                    if !rested && now.duration_since(last_tick + Pace::TICK) <= Pace::TICK * 10 =>
                {
                    last_tick + Pace::TICK
                }
                _ => now,
            });
            rested = false;
            stirred = false;
            ecs.run_schedule(GameTick);
        }
        ecs.clear_trackers();
        if exit_asked(&ecs) {
            // Other holders of the world may outlive the loop: drop every bot with it.
            ecs.clear_all();
            return;
        }
    }
}

/// What says whether one of the swarm's bots (each entity with a connection) is at rest.
type BotAtRest = (
    Option<&'static Physics>,
    Option<&'static Jumping>,
    Option<&'static PhysicsState>,
    Has<ExecutingPath>,
    Has<Mining>,
);

/// Whether no bot of the swarm would move or change in a tick: each is in the world (a bot
/// still joining is not: the chunks the server sends it then are read as they come, not a
/// quarter of a second's worth at once) and stands on the ground with no horizontal speed
/// (azalea rounds a speed under 0.003 to none) and only the pull that gravity gives a bot
/// standing (about -0.078 a tick), out of water and lava, with no key held (walk, jump), no
/// path to follow and nothing being dug. True for a swarm of no bots.
fn all_at_rest(bots: &mut QueryState<BotAtRest, With<RawConnection>>, ecs: &World) -> bool {
    bots.iter(ecs)
        .all(|(physics, jumping, input, following, digging)| {
            physics.is_some_and(|physics| {
                physics.on_ground()
                    && physics.velocity.x == 0.0
                    && physics.velocity.z == 0.0
                    && physics.velocity.y.abs() < 0.1
                    && !physics.was_touching_water
                    && physics.lava_fluid_height == 0.0
            }) && !jumping.is_some_and(|jumping| jumping.0)
                && input.is_none_or(|input| input.move_direction == WalkDirection::None)
                && !following
                && !digging
        })
}

/// Whether a game packet the frames read since the cursor last looked can set a bot at rest
/// moving (see [`stirs`]). Reads every one, so that a later look sees only newer ones.
fn stirring_read(cursor: &mut MessageCursor<ReceiveGamePacketEvent>, ecs: &World) -> bool {
    let Some(messages) = ecs.get_resource::<Messages<ReceiveGamePacketEvent>>() else {
        return false;
    };
    let mut stirred = false;
    for event in cursor.read(messages) {
        stirred |= stirs(
            &event.packet,
            ecs.get::<MinecraftEntityId>(event.entity).copied(),
        );
    }
    stirred
}

/// Whether `packet`, read by the bot whose entity id is `own`, can set it moving while it
/// stands at rest: its ground or the blocks around it change, the world it is in changes, or
/// the server moves or pushes it or changes how it moves. What the server says about other
/// entities does not, except by a boat or shulker it stands on (the slow rest tick finds that);
/// neither do the clock, the tab list, chat, keep-alives, sounds or the inventory, which are
/// most of what a server sends a bot that waits.
fn stirs(packet: &ClientboundGamePacket, own: Option<MinecraftEntityId>) -> bool {
    use ClientboundGamePacket as P;
    let own = |id: MinecraftEntityId| own == Some(id);
    match packet {
        P::BlockUpdate(_)
        | P::SectionBlocksUpdate(_)
        | P::LevelChunkWithLight(_)
        | P::ForgetLevelChunk(_)
        | P::Explode(_)
        | P::PlayerPosition(_)
        | P::PlayerAbilities(_)
        | P::GameEvent(_)
        | P::Respawn(_)
        | P::Login(_)
        | P::SetPassengers(_)
        | P::MoveVehicle(_)
        | P::TickingState(_)
        | P::TickingStep(_) => true,
        P::SetEntityMotion(packet) => own(packet.id),
        P::SetEntityData(packet) => own(packet.id),
        P::TeleportEntity(packet) => own(packet.id),
        P::EntityPositionSync(packet) => own(packet.id),
        P::UpdateAttributes(packet) => own(packet.entity_id),
        P::UpdateMobEffect(packet) => own(packet.entity_id),
        P::RemoveMobEffect(packet) => own(packet.entity_id),
        _ => false,
    }
}

/// Whether an `AppExit` was written (by the swarm's drop) since the last frame.
fn exit_asked(ecs: &World) -> bool {
    ecs.get_resource::<Messages<AppExit>>()
        .is_some_and(|messages| MessageCursor::default().read(messages).next().is_some())
}

/// Every schedule runs its systems one after another on the ECS thread (in the same order
/// as before: the executor keeps every ordering a schedule declares). bevy's default hands
/// each schedule's systems to a pool of threads and wakes it for every run: several schedules
/// a frame, 60 frames a second, for systems that take microseconds each when the bots idle.
/// Waking the pool was most of what 10 idle bots cost (debug build: 6.7-8.2% of a core with
/// it, 1.5-2.6% without; release, 50 bots: 7.9% before, 5.2% after).
fn run_systems_on_this_thread(ecs: &mut World) {
    if let Some(mut schedules) = ecs.get_resource_mut::<Schedules>() {
        for (_, schedule) in schedules.iter_mut() {
            schedule.set_executor_kind(ExecutorKind::SingleThreaded);
        }
    }
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::AtomicU32;

    use azalea::app::Update;
    use azalea::ecs::schedule::{IntoScheduleConfigs, Schedule, ScheduleLabel};
    use azalea::ecs::system::ScheduleSystem;
    use azalea::protocol::packets::ConnectionProtocol;
    use azalea::protocol::packets::game::{
        ClientboundBlockUpdate, ClientboundKeepAlive, ClientboundSetEntityMotion,
    };

    use super::*;

    /// Runs the swarm's loop for `run_for` on a world whose `Update` and `GameTick` only count
    /// their runs and that holds one bot or none (standing still or not); gives (frames,
    /// ticks).
    fn runs(pace: &Pace, bot: Bot, run_for: Duration) -> (u32, u32) {
        runs_reading(pace, bot, run_for, None)
    }

    /// [`runs`], where the third frame reads `packet` for the bot (or for no bot).
    fn runs_reading(
        pace: &Pace,
        bot: Bot,
        run_for: Duration,
        packet: Option<ClientboundGamePacket>,
    ) -> (u32, u32) {
        let frames = Arc::new(AtomicU32::new(0));
        let ticks = Arc::new(AtomicU32::new(0));
        let mut world = World::new();
        world.init_resource::<Messages<AppExit>>();
        world.init_resource::<Messages<ReceiveGamePacketEvent>>();
        let connection = || RawConnection::new_networkless(ConnectionProtocol::Game);
        let entity = match bot {
            Bot::None => world.spawn_empty().id(),
            Bot::Joining => world.spawn(connection()).id(),
            Bot::In(physics) => world.spawn((connection(), physics)).id(),
        };
        let mut packet = packet.map(Arc::new);
        let frame = {
            let frames = frames.clone();
            move |mut read: azalea::ecs::message::MessageWriter<ReceiveGamePacketEvent>| {
                if frames.fetch_add(1, Ordering::SeqCst) == 2
                    && let Some(packet) = packet.take()
                {
                    read.write(ReceiveGamePacketEvent { entity, packet });
                }
            }
        };
        let tick = {
            let ticks = ticks.clone();
            move || {
                ticks.fetch_add(1, Ordering::SeqCst);
            }
        };
        let mut schedule = Schedule::new(GameTick.intern());
        schedule.add_systems(tick);
        world.add_schedule(schedule);
        run_world(world, frame, pace, run_for);
        (frames.load(Ordering::SeqCst), ticks.load(Ordering::SeqCst))
    }

    /// Runs the swarm's loop on `world` (which holds a `GameTick` schedule) with `frame` as its
    /// `Update`, for `run_for`; then stops it as a swarm's drop does.
    fn run_world<M>(
        mut world: World,
        frame: impl IntoScheduleConfigs<ScheduleSystem, M>,
        pace: &Pace,
        run_for: Duration,
    ) {
        let mut schedule = Schedule::new(Update.intern());
        schedule.add_systems(frame);
        world.add_schedule(schedule);
        let ecs = Arc::new(RwLock::new(world));
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .unwrap();
        runtime.block_on(async {
            let stop = async {
                tokio::time::sleep(run_for).await;
                ecs.write().write_message(AppExit::Success);
                pace.wake();
            };
            tokio::join!(run_schedules(&ecs, Update.intern(), pace), stop);
        });
    }

    /// The bot in the world of [`runs`].
    enum Bot {
        None,
        /// Connected, not yet in the world (no physics).
        Joining,
        In(Physics),
    }

    /// A bot standing on the ground: gravity's pull only.
    fn standing() -> Physics {
        let mut physics = Physics::default();
        physics.set_on_ground(true);
        physics.velocity.y = -0.0784;
        physics
    }

    #[test]
    fn waiting_bots_run_one_frame_a_tick_and_acting_ones_more() {
        let mut falling = standing();
        falling.set_on_ground(false);
        let (frames, ticks) = runs(
            &Pace::default(),
            Bot::In(falling),
            Duration::from_millis(500),
        );
        // (The stop wakes the loop for a frame of its own, tick or not.)
        assert!(
            (ticks..=ticks + 1).contains(&frames),
            "idle: every frame but the stop's is a tick's: {frames} frames, {ticks} ticks"
        );
        // A tick at once, then every 50 ms.
        assert!((2..=12).contains(&ticks), "{ticks} ticks in half a second");

        let pace = Pace::default();
        pace.acting(true);
        let (frames, ticks) = runs(&pace, Bot::In(standing()), Duration::from_secs(1));
        // About 112 frames (azalea's rule) and 20 ticks when the thread wakes on time; more
        // frames than ticks unless every wake-up came two frames late.
        assert!(
            frames > ticks,
            "acting: {frames} frames, {ticks} ticks in a second"
        );
        assert!((2..=22).contains(&ticks), "{ticks} ticks in a second");
    }

    #[test]
    fn bots_at_rest_tick_only_when_stirred_unless_a_tick_is_awaited() {
        for bot in [Bot::In(standing()), Bot::None] {
            let (frames, ticks) = runs(&Pace::default(), bot, Duration::from_millis(1500));
            // The first tick at once, the next rest tick not for 5 s; frames four times a
            // second, and one a tick after the tick (the frame that sees the bots at rest).
            assert_eq!(ticks, 1, "{ticks} ticks in 1.5 s at rest");
            assert!(
                (5..=10).contains(&frames),
                "{frames} frames in 1.5 s at rest"
            );
        }

        // A block changed: the frame that read it is followed by a tick.
        let (_, ticks) = runs_reading(
            &Pace::default(),
            Bot::In(standing()),
            Duration::from_millis(1500),
            Some(ClientboundGamePacket::BlockUpdate(ClientboundBlockUpdate {
                pos: azalea::BlockPos::new(0, 64, 0),
                block_state: Default::default(),
            })),
        );
        assert_eq!(ticks, 2, "a block update read at rest: {ticks} ticks");
        // The server's clock is not news to a bot at rest.
        let (_, ticks) = runs_reading(
            &Pace::default(),
            Bot::In(standing()),
            Duration::from_millis(1500),
            Some(ClientboundGamePacket::KeepAlive(ClientboundKeepAlive {
                id: 7,
            })),
        );
        assert_eq!(ticks, 1, "a keep-alive read at rest: {ticks} ticks");

        let mut pushed = standing();
        pushed.velocity.x = 0.2;
        for (bot, what) in [(Bot::In(pushed), "moving"), (Bot::Joining, "joining")] {
            let (frames, ticks) = runs(&Pace::default(), bot, Duration::from_millis(500));
            assert!(
                (ticks..=ticks + 1).contains(&frames),
                "a {what} bot ticks every frame but the stop's: {frames} frames, {ticks} ticks"
            );
        }

        let pace = Pace::default();
        let awaited = pace.awaiting_ticks();
        let (frames, ticks) = runs(&pace, Bot::In(standing()), Duration::from_millis(500));
        // (Two frames more: the wait's wake-up, taken by the first frame that sleeps, and the
        // stop's.)
        assert!(
            frames <= ticks + 2,
            "an awaited tick always runs: {frames} frames, {ticks} ticks"
        );
        assert!(ticks >= 5, "{ticks} ticks in half a second");
        drop(awaited);
        assert!(!pace.ticks_awaited());
    }

    #[test]
    fn only_a_push_of_its_own_stirs_a_bot() {
        let push = |id| {
            ClientboundGamePacket::SetEntityMotion(ClientboundSetEntityMotion {
                id: MinecraftEntityId(id),
                delta: Default::default(),
            })
        };
        let own = Some(MinecraftEntityId(5));
        assert!(stirs(&push(5), own));
        assert!(!stirs(&push(6), own), "another entity's push");
        assert!(!stirs(&push(5), None), "a bot not yet in the world");
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn a_resting_swarm_reads_when_a_socket_has_something_to_read() {
        use std::io::{Read, Write};
        use std::os::fd::AsFd;
        use std::os::unix::net::UnixStream;

        // The bot's connection: the frames read what the server end writes, as azalea does.
        let (bot_end, mut server_end) = UnixStream::pair().unwrap();
        bot_end.set_nonblocking(true).unwrap();
        let copy = bot_end.as_fd().try_clone_to_owned().unwrap();
        let mut world = World::new();
        world.init_resource::<Messages<AppExit>>();
        world.add_schedule(Schedule::new(GameTick.intern()));
        let bot = world
            .spawn((
                RawConnection::new_networkless(ConnectionProtocol::Game),
                standing(),
            ))
            .id();
        let sockets = Sockets::new().unwrap();
        sockets.watch(bot, copy);
        world.insert_resource(sockets);
        let started = Instant::now();
        let frames = Arc::new(Mutex::new(Vec::<(Duration, usize)>::new()));
        let frame = {
            let frames = frames.clone();
            let mut bot_end = bot_end;
            move || {
                let mut read = [0; 16];
                let got = bot_end.read(&mut read).unwrap_or(0);
                frames.lock().push((started.elapsed(), got));
            }
        };
        let writer = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(700));
            server_end.write_all(b"news").unwrap();
            server_end
        });
        run_world(world, frame, &Pace::default(), Duration::from_millis(2000));
        drop(writer.join());
        let frames = frames.lock();
        // A frame and a tick at once, the frame of the next tick that finds the bot at rest,
        // then none until the server writes, one that reads it, and the stop's: on the rest
        // timer two seconds are eight frames or more.
        assert!(
            frames.len() <= 5,
            "{} frames in 2 s at rest: {frames:?}",
            frames.len()
        );
        let (read_at, _) = frames
            .iter()
            .find(|(_, got)| *got > 0)
            .expect("a frame read what the server wrote");
        // The rest tick is 5 s away: only the socket can have woken the loop this soon.
        assert!(
            *read_at < Duration::from_millis(1900),
            "read {read_at:?} after the start, 700 ms after the write"
        );
    }

    #[test]
    fn a_swarm_keeps_its_pace_a_while_after_the_last_skill_ends() {
        let pace = Pace::default();
        assert!(!pace.busy());
        pace.acting(true);
        pace.acting(true);
        pace.acting(false);
        assert!(pace.busy(), "one of two skills still runs");
        pace.acting(false);
        assert!(pace.busy(), "settling");
        pace.acting.lock().1 = Some(Instant::now() - Pace::SETTLE);
        assert!(!pace.busy());
    }
}
