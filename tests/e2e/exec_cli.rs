//! `odyssey exec` as a user runs it.

use std::time::Duration;

use agent::session::bundled_server::BundledServer;
use protocol::BlockPos;

use crate::support::{connect, count_of, exec_report, odyssey, runtime, skill_folder, wait_until};

#[test]
fn exec_walks_to_a_block_digs_it_and_picks_up_the_drop() {
    let server = BundledServer::start().unwrap();
    let runtime = runtime();
    let operator = connect(&runtime, &server.address(), "operator");
    let spawn = BlockPos::from(operator.position().unwrap());
    let log = BlockPos::new(spawn.x + 4, spawn.y, spawn.z + 2);
    operator
        .chat(&format!("/setblock {} {} {} oak_log", log.x, log.y, log.z))
        .unwrap();
    let block_name = |pos| operator.block_at(pos).unwrap().map(|block| block.name);
    wait_until("the log is placed", Duration::from_secs(10), || {
        block_name(log).as_deref() == Some("oak_log")
    });

    let output = odyssey(&[
        "exec",
        "mineWoodLog",
        "--server",
        &server.address(),
        "--username",
        "miner",
    ]);
    let report = exec_report(&output);
    assert!(
        output.status.success(),
        "exec failed: {report:#}\nserver log:\n{}",
        server.log()
    );
    assert_eq!(report["success"], true);
    assert_eq!(report["result"], 1, "one log mined");
    assert_eq!(count_of(&report["inventory_before"], "oak_log"), 0);
    assert_eq!(
        count_of(&report["inventory_after"], "oak_log"),
        1,
        "the drop was picked up: {report:#}"
    );
    assert_eq!(report["chat"], serde_json::json!(["I mined 1 oak_log"]));
    // Another client hears from the server that the block is gone.
    wait_until("the server reports air", Duration::from_secs(10), || {
        block_name(log).as_deref() == Some("air")
    });
}

#[test]
fn exec_of_an_unknown_skill_lists_the_closest_names() {
    let server = BundledServer::start().unwrap();
    let output = odyssey(&[
        "exec",
        "mineBlok",
        "--server",
        &server.address(),
        "--username",
        "typo",
    ]);
    let report = exec_report(&output);
    assert_eq!(output.status.code(), Some(1));
    assert_eq!(report["error"]["kind"], "unknown_skill");
    let message = report["error"]["message"].as_str().unwrap();
    assert!(message.contains("did you mean mineBlock"), "{message}");
}

#[test]
fn exec_of_a_throwing_skill_reports_file_and_line_and_a_busy_one_is_stopped() {
    let skills = skill_folder(&[
        (
            "thrower",
            "async function thrower(bot) {\n  bot.chat('about to fail');\n  null.dig();\n}\n",
        ),
        (
            "spinner",
            "async function spinner(bot) { while (true) {} }\n",
        ),
    ]);
    let thrower = skills.path().join("thrower.js");
    let server = BundledServer::start().unwrap();
    let skills_dir = skills.path().to_str().unwrap();

    let output = odyssey(&[
        "exec",
        "thrower",
        "--server",
        &server.address(),
        "--skills",
        skills_dir,
    ]);
    let report = exec_report(&output);
    assert_eq!(output.status.code(), Some(1));
    assert_eq!(report["error"]["kind"], "threw");
    assert_eq!(report["error"]["file"], thrower.to_str().unwrap());
    assert_eq!(report["error"]["line"], 3);
    assert_eq!(report["chat"], serde_json::json!(["about to fail"]));

    let output = odyssey(&[
        "exec",
        "spinner",
        "--server",
        &server.address(),
        "--skills",
        skills_dir,
        "--timeout",
        "1",
    ]);
    let report = exec_report(&output);
    assert_eq!(output.status.code(), Some(1));
    assert_eq!(report["error"]["kind"], "timeout");
}

#[test]
fn exec_without_a_server_at_the_address_fails_clearly() {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let address = format!("127.0.0.1:{port}");
    let output = odyssey(&["exec", "mineBlock", "--server", &address]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "stderr: {stderr}");
    assert!(
        stderr.contains(&format!("cannot connect to {address}")),
        "stderr: {stderr}"
    );
    assert!(output.stdout.is_empty());
}

#[test]
fn a_duration_that_is_not_one_is_refused_by_name() {
    let output = odyssey(&["exec", "mineBlock", "--timeout", "-1"]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "stderr: {stderr}");
    assert!(
        stderr.contains("--timeout")
            && stderr.contains("-1 is not a duration: give a number above 0"),
        "stderr: {stderr}"
    );
    assert!(output.stdout.is_empty());
}
