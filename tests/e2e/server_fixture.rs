//! The bundled test server's fixture: ready line, bounded start, no orphans.

use std::net::TcpStream;
use std::time::Duration;

use agent::session::bundled_server::{BundledServer, ServerError};

use crate::support::wait_until;

fn accepts_connections(port: u16) -> bool {
    TcpStream::connect(("127.0.0.1", port)).is_ok()
}

#[test]
fn the_server_listens_once_ready_and_stops_when_dropped() {
    let server = BundledServer::start().unwrap();
    let port = server.port();
    assert!(accepts_connections(port));
    assert!(
        server.log().contains("odyssey-test-server ready"),
        "{}",
        server.log()
    );
    let world = server
        .world_folder()
        .expect("the ready line names the world folder");
    assert!(world.is_dir(), "{}", world.display());
    drop(server);
    wait_until("the port is closed", Duration::from_secs(5), || {
        !accepts_connections(port)
    });
    assert!(!world.exists(), "{} is left behind", world.display());
}

#[test]
fn a_server_that_ignores_its_stdin_closing_is_killed_and_its_world_folder_removed() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("node_modules")).unwrap();
    let world = dir.path().join("world");
    std::fs::create_dir(&world).unwrap();
    std::fs::write(world.join("level.dat"), "").unwrap();
    std::fs::write(
        dir.path().join("start.js"),
        format!(
            "console.log('odyssey-test-server ready port=1 version=26.1 world={}');\n\
             process.stdin.on('end', () => {{}}); process.stdin.resume(); setInterval(() => {{}}, 1000)",
            world.display()
        ),
    )
    .unwrap();
    let server =
        BundledServer::start_in(dir.path(), agent::session::bundled_server::World::Flat).unwrap();
    assert_eq!(server.world_folder().as_deref(), Some(world.as_path()));
    drop(server);
    assert!(!world.exists(), "{} is left behind", world.display());
}

#[test]
fn a_panicking_test_leaves_no_server_behind() {
    let mut port = 0;
    let panicked = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let server = BundledServer::start().unwrap();
        port = server.port();
        panic!("a failing test");
    }));
    assert!(panicked.is_err());
    wait_until("the port is closed", Duration::from_secs(5), || {
        !accepts_connections(port)
    });
}

#[test]
fn a_server_that_dies_at_start_is_an_error_carrying_its_log() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("node_modules")).unwrap();
    std::fs::write(
        dir.path().join("start.js"),
        "console.error('world folder is read-only'); process.exit(3)",
    )
    .unwrap();
    let err = BundledServer::start_in(dir.path(), agent::session::bundled_server::World::Flat)
        .err()
        .expect("start fails");
    assert!(matches!(err, ServerError::Exited { .. }), "{err}");
    assert!(
        err.to_string().contains("world folder is read-only"),
        "{err}"
    );
}
