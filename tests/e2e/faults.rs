//! Faults on the wire between the bot and the server, made by a proxy of the test's own:
//! latency, a cut connection, garbled bytes, a server that stops answering, one that never
//! speaks. Each ends in a clear error or a reconnection, never a panic or a hang.

use std::sync::Arc;
use std::time::{Duration, Instant};

use agent::session::bundled_server::BundledServer;
use protocol::{Bot, ConnectOptions};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};

use crate::support::{Serve, runtime, skill_folder};

/// What the proxy does to the bytes now; it can be changed while connections are open.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Fault {
    Pass,
    /// Holds each chunk this long before passing it on, both ways.
    Delay(Duration),
    /// Takes what either side sends and passes nothing on: a server that stops answering.
    Silence,
    /// Flips every byte of the next chunk from the server, then passes again.
    Garble,
    /// Closes every open connection (new ones pass).
    Cut,
}

/// A TCP proxy on 127.0.0.1 in front of `upstream`.
struct FaultProxy {
    address: String,
    fault: Arc<parking_lot::Mutex<Fault>>,
    /// Bumped by a cut: connections opened before it end.
    cuts: Arc<std::sync::atomic::AtomicU64>,
    /// When bytes from the server were last passed on to a bot.
    passed: Arc<parking_lot::Mutex<Instant>>,
}

impl FaultProxy {
    fn start(runtime: &tokio::runtime::Runtime, upstream: String) -> FaultProxy {
        let listener = runtime.block_on(TcpListener::bind("127.0.0.1:0")).unwrap();
        let address = listener.local_addr().unwrap().to_string();
        let fault = Arc::new(parking_lot::Mutex::new(Fault::Pass));
        let cuts = Arc::new(std::sync::atomic::AtomicU64::new(0));
        let passed = Arc::new(parking_lot::Mutex::new(Instant::now()));
        let (shared_fault, shared_cuts, shared_passed) =
            (fault.clone(), cuts.clone(), passed.clone());
        runtime.spawn(async move {
            while let Ok((client, _)) = listener.accept().await {
                let Ok(server) = TcpStream::connect(&upstream).await else {
                    continue;
                };
                let generation = shared_cuts.load(std::sync::atomic::Ordering::SeqCst);
                let (client_read, client_write) = client.into_split();
                let (server_read, server_write) = server.into_split();
                for (from, to, from_server) in [
                    (
                        Box::new(client_read) as Box<dyn tokio::io::AsyncRead + Unpin + Send>,
                        Box::new(server_write) as Box<dyn tokio::io::AsyncWrite + Unpin + Send>,
                        false,
                    ),
                    (Box::new(server_read), Box::new(client_write), true),
                ] {
                    let (fault, cuts) = (shared_fault.clone(), shared_cuts.clone());
                    let passed = from_server.then(|| shared_passed.clone());
                    tokio::spawn(pump(from, to, fault, cuts, generation, passed));
                }
            }
        });
        FaultProxy {
            address,
            fault,
            cuts,
            passed,
        }
    }

    fn set(&self, fault: Fault) {
        if fault == Fault::Cut {
            self.cuts.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            *self.fault.lock() = Fault::Pass;
        } else {
            *self.fault.lock() = fault;
        }
    }
}

/// Passes one direction's bytes on, as the fault says, until either side closes or a cut.
/// The server's direction has `passed`, set to when it last passed bytes on.
async fn pump(
    mut from: Box<dyn tokio::io::AsyncRead + Unpin + Send>,
    mut to: Box<dyn tokio::io::AsyncWrite + Unpin + Send>,
    fault: Arc<parking_lot::Mutex<Fault>>,
    cuts: Arc<std::sync::atomic::AtomicU64>,
    generation: u64,
    passed: Option<Arc<parking_lot::Mutex<Instant>>>,
) {
    let from_server = passed.is_some();
    let mut buffer = vec![0u8; 16 * 1024];
    let cut = || cuts.load(std::sync::atomic::Ordering::SeqCst) != generation;
    loop {
        let read = tokio::select! {
            read = from.read(&mut buffer) => read,
            // Wakes now and then to see a cut while nothing flows.
            () = tokio::time::sleep(Duration::from_millis(100)) => {
                if cut() { return; }
                continue;
            }
        };
        let Ok(n @ 1..) = read else { return };
        if cut() {
            return;
        }
        let now = *fault.lock();
        let chunk = &mut buffer[..n];
        match now {
            Fault::Pass | Fault::Cut => {}
            Fault::Delay(delay) => tokio::time::sleep(delay).await,
            Fault::Silence => continue,
            Fault::Garble if from_server => {
                chunk.iter_mut().for_each(|byte| *byte = !*byte);
                *fault.lock() = Fault::Pass;
            }
            Fault::Garble => {}
        }
        if to.write_all(chunk).await.is_err() {
            return;
        }
        if let Some(passed) = &passed {
            *passed.lock() = Instant::now();
        }
    }
}

/// A bot through `proxy` that gives a silent server `silence` before it gives up.
fn connect_through(
    runtime: &tokio::runtime::Runtime,
    proxy: &FaultProxy,
    username: &str,
    silence: Duration,
) -> Result<Bot, protocol::ProtocolError> {
    runtime.block_on(Bot::connect(ConnectOptions {
        silence_timeout: silence,
        spawn_timeout: Duration::from_secs(20),
        ..ConnectOptions::new(&proxy.address, username)
    }))
}

/// Waits for the bot's connection to end, at most `limit`; its reason.
fn lost_within(runtime: &tokio::runtime::Runtime, bot: &Bot, limit: Duration) -> String {
    eprintln!("waiting for {} to be disconnected", bot.username());
    runtime
        .block_on(async { tokio::time::timeout(limit, bot.disconnected()).await })
        .unwrap_or_else(|_| panic!("still connected {limit:?} after the fault"))
}

#[test]
fn each_fault_on_the_wire_ends_in_a_clear_error_or_is_survived() {
    let server = BundledServer::start().unwrap();
    let runtime = runtime();
    let proxy = FaultProxy::start(&runtime, server.address());

    // Latency: slower, but the bot plays on.
    proxy.set(Fault::Delay(Duration::from_millis(150)));
    let slow = connect_through(&runtime, &proxy, "slow", Duration::from_secs(30)).unwrap();
    runtime.block_on(slow.wait_ticks(20)).unwrap();
    assert!(slow.position().is_ok() && slow.is_connected());
    proxy.set(Fault::Pass);

    // A cut connection: the reason, and every call after it names the server.
    let cut = connect_through(&runtime, &proxy, "cut", Duration::from_secs(30)).unwrap();
    proxy.set(Fault::Cut);
    let reason = lost_within(&runtime, &cut, Duration::from_secs(20));
    assert!(!reason.is_empty());
    let err = cut.position().unwrap_err().to_string();
    assert!(err.contains(&proxy.address), "{err}");
    drop(slow);

    // A server that stops answering: given up after the silence allowed.
    let hushed = connect_through(&runtime, &proxy, "hushed", Duration::from_secs(3)).unwrap();
    proxy.set(Fault::Silence);
    let reason = lost_within(&runtime, &hushed, Duration::from_secs(20));
    assert!(reason.contains("sent nothing for 3 s"), "{reason}");
    // Counted from the last bytes it was sent, not from the fault: a bot standing still may
    // have heard its last packet (the clock, once a second) a second before the silence began.
    let quiet = proxy.passed.lock().elapsed();
    assert!(
        quiet >= Duration::from_secs(3),
        "given up {quiet:?} after the last bytes"
    );
    proxy.set(Fault::Cut);

    // Garbled bytes from the server: the connection ends (the stream cannot be read) and
    // the process goes on.
    let garbled = connect_through(&runtime, &proxy, "garbled", Duration::from_secs(5)).unwrap();
    proxy.set(Fault::Garble);
    let reason = lost_within(&runtime, &garbled, Duration::from_secs(30));
    assert!(!reason.is_empty());

    // A server that accepts the connection and never speaks: connect fails in its time.
    proxy.set(Fault::Silence);
    let started = Instant::now();
    let err = connect_through(&runtime, &proxy, "unheard", Duration::from_secs(3))
        .err()
        .expect("no bot joins a server that never speaks");
    assert!(err.to_string().contains(&proxy.address), "{err}");
    assert!(started.elapsed() < Duration::from_secs(60));
    proxy.set(Fault::Cut);
}

#[test]
fn serve_through_a_cut_connection_reconnects_and_runs_the_next_request() {
    let server = BundledServer::start().unwrap();
    let runtime = runtime();
    let proxy = FaultProxy::start(&runtime, server.address());
    let skills = skill_folder(&[(
        "where",
        "async function where(bot) { return bot.entity.position.y; }",
    )]);
    // `Serve` connects to a bundled server's address; here it is the proxy's.
    let mut serve = Serve::start_at(
        &["serve"],
        &proxy.address,
        skills.path(),
        &["--username", "wired"],
    );
    assert_eq!(serve.run("where")["success"], true);
    proxy.set(Fault::Cut);
    serve.next_event("disconnected");
    serve.next_event("reconnected");
    assert_eq!(serve.run("where")["success"], true);
    // Garbled bytes: the same (the idle server's next packet is the garbled one).
    proxy.set(Fault::Garble);
    serve.next_event("disconnected");
    let back = serve.next_event("reconnected");
    assert!(back["tries"].as_u64().unwrap() >= 1);
    assert_eq!(serve.run("where")["success"], true);
}
