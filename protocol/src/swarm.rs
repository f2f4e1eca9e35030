//! Bots that share one azalea ECS, as azalea's own swarm does: one thread ticks every bot, and
//! bots in the same world share its chunks and entities instead of each keeping a copy. Every
//! bot is in a swarm: `Bot::connect` without one starts a swarm of its own.

use std::sync::Arc;

use std::time::Duration;

use azalea::app::{App, AppExit, PluginsState};
use azalea::auto_reconnect::AutoReconnectDelay;
use azalea::core::tick::GameTick;
use azalea::ecs::message::{MessageCursor, Messages};
use azalea::ecs::schedule::InternedScheduleLabel;
use azalea::ecs::world::World;
use parking_lot::RwLock;
use tokio::time::MissedTickBehavior;

use crate::ProtocolError;

/// One azalea ECS and the thread that runs it. The bots in it hold it; when the last holder
/// lets go, the ECS stops and its thread ends.
pub struct Swarm {
    pub(crate) ecs: Arc<RwLock<World>>,
    /// The ECS thread's runtime: each bot's event loop runs there, so a bot keeps reading its
    /// events whatever runtime (or none) connected it.
    pub(crate) runtime: tokio::runtime::Handle,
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
        std::thread::Builder::new()
            .name(format!("azalea {address}"))
            .spawn(move || run_ecs(started_tx))
            .map_err(|err| error(err.to_string()))?;
        let (ecs, runtime) = started_rx
            .recv()
            .map_err(|_| error("the ECS thread stopped".to_string()))?
            .map_err(error)?;
        Ok(Arc::new(Swarm { ecs, runtime }))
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
    }
}

type Started = Result<(Arc<RwLock<World>>, tokio::runtime::Handle), String>;

/// How often the ECS runs: the game's tick. azalea's own runner handles packets 60 times a
/// second (a client's frame rate) and ticks the game 20 times; a bot draws no frames, and the
/// world it plays in moves 20 times a second, so here the packets are handled once a tick,
/// just before it. An idle swarm does a third of the work for it.
const TICK: Duration = Duration::from_millis(50);

/// The ECS thread: azalea's plugins (those `Client::join` installs) on a LocalSet, until the
/// swarm is dropped.
fn run_ecs(started: std::sync::mpsc::SyncSender<Started>) {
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
        while app.plugins_state() == PluginsState::Adding {
            tokio::task::yield_now().await;
        }
        app.finish();
        app.cleanup();
        let main = app.main_mut();
        let Some(frame) = main.update_schedule else {
            let _ = started.send(Err("azalea's app has no main schedule".to_string()));
            return;
        };
        let ecs = Arc::new(RwLock::new(std::mem::take(main.world_mut())));
        // A bot framework reports a lost connection; reconnecting is the caller's decision.
        ecs.write().remove_resource::<AutoReconnectDelay>();
        let _ = started.send(Ok((ecs.clone(), tokio::runtime::Handle::current())));
        // The bots' own tasks run on this LocalSet while the loop waits for the next tick.
        run_schedules(&ecs, frame).await;
    });
}

/// Runs the main schedule (packets in and out, events) and then `GameTick` (physics, the
/// pathfinder, mining) once a tick, until the swarm is dropped. Ticks missed while the thread
/// was held up are caught up, but never more than ten at once (the server would have moved on).
async fn run_schedules(ecs: &RwLock<World>, frame: InternedScheduleLabel) -> AppExit {
    let mut ticks = tokio::time::interval(TICK);
    ticks.set_missed_tick_behavior(MissedTickBehavior::Burst);
    loop {
        if ticks.tick().await.elapsed() > TICK * 10 {
            ticks.reset();
        }
        let mut ecs = ecs.write();
        ecs.run_schedule(frame);
        ecs.run_schedule(GameTick);
        ecs.clear_trackers();
        let exit = ecs
            .get_resource::<Messages<AppExit>>()
            .and_then(|messages| MessageCursor::default().read(messages).next().cloned());
        if let Some(exit) = exit {
            // Disconnects the bots that are left, and lets go of what they held.
            ecs.clear_all();
            return exit;
        }
    }
}
