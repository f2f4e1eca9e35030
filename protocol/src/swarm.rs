//! Bots that share one azalea ECS, as azalea's own swarm does: one thread ticks every bot, and
//! bots in the same world share its chunks and entities instead of each keeping a copy. Every
//! bot is in a swarm: `Bot::connect` without one starts a swarm of its own.

use std::sync::Arc;

use azalea::app::{App, AppExit};
use azalea::auto_reconnect::AutoReconnectDelay;
use azalea::ecs::schedule::{ExecutorKind, Schedules};
use azalea::ecs::world::World;
use parking_lot::RwLock;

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
        // The runner spawns the schedule loop on this LocalSet.
        let (ecs, start_running, exited) = azalea::start_ecs_runner(app.main_mut());
        // A bot framework reports a lost connection; reconnecting is the caller's decision.
        ecs.write().remove_resource::<AutoReconnectDelay>();
        run_systems_on_this_thread(&mut ecs.write());
        start_running();
        let _ = started.send(Ok((ecs, tokio::runtime::Handle::current())));
        let _ = exited.await;
    });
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
