//! Which bots of a swarm have something to read. While every bot rests, a frame that finds no
//! packet is wasted: one idle bot hears the server about once a second (its clock), yet its
//! frames ran four times a second. The swarm keeps a copy of each bot's socket in an epoll set
//! of its own and runs a rest frame when one of them has data (or hangs up), not on a timer.
//!
//! The set is watched by the ECS thread's reactor only while the swarm waits for it. Sockets
//! watched by the reactor directly woke the thread for every packet that came in, frame or
//! sleep: 50 idle bots hear about 150 a second, and cost more CPU that way than the frames
//! the watching saved.
//!
//! azalea keeps the socket inside its connection, out of reach, so the copy is taken where the
//! connection is made: the task that connects a bot (azalea's `CreateConnectionTask`) is
//! wrapped, and the descriptor duplicated as it ends. The copy lives exactly as long as azalea's
//! `RawConnection`: a copy still open would keep the connection open after azalea dropped it.

#[cfg(target_os = "linux")]
pub(crate) use epoll::Sockets;

#[cfg(target_os = "linux")]
mod epoll {
    use std::collections::HashMap;
    use std::os::fd::{AsFd, OwnedFd};
    use std::sync::Arc;

    use azalea::app::App;
    use azalea::bevy_tasks::IoTaskPool;
    use azalea::connection::RawConnection;
    use azalea::ecs::entity::Entity;
    use azalea::ecs::lifecycle::{Insert, Replace};
    use azalea::ecs::observer::On;
    use azalea::ecs::resource::Resource;
    use azalea::ecs::system::{Query, Res};
    use azalea::join::CreateConnectionTask;
    use parking_lot::Mutex;
    use rustix::event::epoll;
    use tokio::io::Interest;
    use tokio::io::unix::AsyncFd;

    /// The bots' sockets, watched for something to read. Shared by the swarm's loop, which
    /// waits on them, and the ECS (a resource), whose observers add and drop them as
    /// connections come and go.
    #[derive(Clone)]
    pub(crate) struct Sockets(Arc<Set>);

    // (bevy's derive names the `bevy_ecs` crate, which azalea re-exports under another name.)
    impl Resource for Sockets {}

    struct Set {
        /// The epoll instance the copies are in (level-triggered: a socket with data unread
        /// makes it readable).
        poll: OwnedFd,
        watched: Mutex<Watched>,
    }

    #[derive(Default)]
    struct Watched {
        /// Connections made whose `RawConnection` is not yet in place, by bot: a copy of
        /// each socket, taken as azalea's connecting task ended.
        made: HashMap<Entity, OwnedFd>,
        /// The copy of each connected bot's socket, in the epoll set.
        live: HashMap<Entity, OwnedFd>,
    }

    impl Sockets {
        /// Installs the observers that keep the sockets of `app`'s bots watched. Without an
        /// epoll set (the system refused one), the swarm's rest frames run on their timer.
        pub(crate) fn install(app: &mut App) {
            match Sockets::new() {
                Ok(sockets) => {
                    app.insert_resource(sockets)
                        .add_observer(copy_when_connected)
                        .add_observer(watch_connection)
                        .add_observer(forget_connection);
                }
                Err(err) => tracing::debug!("no epoll set for the bots' sockets: {err}"),
            }
        }

        pub(crate) fn new() -> std::io::Result<Sockets> {
            let poll = epoll::create(epoll::CreateFlags::CLOEXEC)?;
            Ok(Sockets(Arc::new(Set {
                poll,
                watched: Mutex::default(),
            })))
        }

        /// Whether each of `connected` connections is watched: only then can a frame wait
        /// for a socket (a bot whose socket could not be copied is read on the rest timer).
        pub(crate) fn watch_all(&self, connected: usize) -> bool {
            self.0.watched.lock().live.len() == connected
        }

        /// Watches `socket` (a copy, closed when the watch ends) as `bot`'s, instead of the
        /// one it had.
        pub(crate) fn watch(&self, bot: Entity, socket: OwnedFd) {
            self.forget(bot);
            let flags = epoll::EventFlags::IN | epoll::EventFlags::RDHUP;
            let data = epoll::EventData::new_u64(bot.to_bits());
            match epoll::add(&self.0.poll, &socket, data, flags) {
                Ok(()) => {
                    self.0.watched.lock().live.insert(bot, socket);
                }
                // Its frames then run on the rest timer (see `watch_all`).
                Err(err) => tracing::debug!("a bot's socket cannot be watched: {err}"),
            }
        }

        fn forget(&self, bot: Entity) {
            let gone = self.0.watched.lock().live.remove(&bot);
            if let Some(socket) = gone {
                // Out of the set before it is closed: closing only the copy leaves it in the
                // set while azalea's descriptor of the same socket is still open.
                let _ = epoll::delete(&self.0.poll, &socket);
            }
        }

        /// Resolves once one of the watched sockets has something to read or has closed.
        /// Must be called on the ECS thread, whose reactor watches the set for the wait.
        pub(crate) async fn readable(&self) {
            // Safety: the set's descriptor is open while `self` lives, which the registration
            // does not outlive (dropped at the end of this call), and always the same one.
            let lent =
                unsafe { AsyncFd::register_with_interest(self.0.poll.as_fd(), Interest::READABLE) };
            // Without the reactor, the frame runs now (the rest frame's spacing is kept).
            if let Ok(lent) = lent {
                let _ = lent.readable().await;
            }
        }
    }

    /// Wraps the task azalea spawned to connect a bot, so that the socket it makes is copied
    /// into [`Sockets`] before azalea takes the connection up.
    fn copy_when_connected(
        insert: On<Insert, CreateConnectionTask>,
        mut tasks: Query<&mut CreateConnectionTask>,
        sockets: Res<Sockets>,
    ) {
        let Ok(mut task) = tasks.get_mut(insert.entity) else {
            return;
        };
        let bot = insert.entity;
        // A copy from a connection made before this one and never taken up (it was replaced
        // by this attempt) would otherwise keep that connection open should this one fail.
        drop(sockets.0.watched.lock().made.remove(&bot));
        let sockets = sockets.clone();
        let pool = IoTaskPool::get();
        let connecting = std::mem::replace(&mut task.0, pool.spawn(std::future::pending()));
        task.0 = pool.spawn(async move {
            let connected = connecting.await;
            if let Ok(connection) = &connected {
                let socket = connection.reader.raw.read_stream.as_ref().as_fd();
                match socket.try_clone_to_owned() {
                    Ok(copy) => {
                        sockets.0.watched.lock().made.insert(bot, copy);
                    }
                    Err(err) => tracing::debug!("a bot's socket cannot be copied: {err}"),
                }
            }
            connected
        });
    }

    /// azalea took a connection up: its socket's copy is watched from now on.
    fn watch_connection(insert: On<Insert, RawConnection>, sockets: Res<Sockets>) {
        let made = sockets.0.watched.lock().made.remove(&insert.entity);
        if let Some(socket) = made {
            sockets.watch(insert.entity, socket);
        }
    }

    /// A connection is dropped (the bot left, was kicked, reconnects or is gone): its copy
    /// is closed with it.
    fn forget_connection(replace: On<Replace, RawConnection>, sockets: Res<Sockets>) {
        sockets.forget(replace.entity);
    }
}

/// Elsewhere the rest frames run on the rest timer: no socket is watched.
#[cfg(not(target_os = "linux"))]
#[derive(Clone)]
pub(crate) struct Sockets;

#[cfg(not(target_os = "linux"))]
impl azalea::ecs::resource::Resource for Sockets {}

#[cfg(not(target_os = "linux"))]
impl Sockets {
    pub(crate) fn install(_app: &mut azalea::app::App) {}

    pub(crate) fn watch_all(&self, _connected: usize) -> bool {
        false
    }

    pub(crate) async fn readable(&self) {}
}
