//! Hot reload in `odyssey serve`: skill files rewritten while the bot stays connected.

use std::process::Command;
use std::time::Duration;

use agent::session::bundled_server::BundledServer;

use crate::support::{Serve, connect, runtime, skill_folder, wait_until};

fn probe(version: u32) -> String {
    format!(
        "async function probe(bot) {{\n  globalThis.calls = (globalThis.calls ?? 0) + 1;\n  bot.chat(\"version {version}\");\n  return {{ version: {version}, calls }};\n}}\n"
    )
}

#[test]
fn edits_take_effect_on_the_next_call_without_a_reconnect() {
    let server = BundledServer::start().unwrap();
    let skills = skill_folder(&[("probe", &probe(1))]);
    let file = skills.path().join("probe.js");
    let mut serve = Serve::start(
        &["serve"],
        &server,
        skills.path(),
        &["--watch", "--username", "reloader"],
    );

    let first = serve.run("probe");
    assert_eq!(
        first["result"],
        serde_json::json!({ "version": 1, "calls": 1 }),
        "{first}"
    );
    let entity_id = first["entity_id"].clone();

    std::fs::write(&file, probe(2)).unwrap();
    let reloaded = serve.next_event("reloaded");
    assert_eq!(reloaded["changed"], serde_json::json!(["probe"]));
    let second = serve.run("probe");
    // New code, same connection, and the JS state skills keep between calls survived.
    assert_eq!(
        second["result"],
        serde_json::json!({ "version": 2, "calls": 2 }),
        "{second}"
    );
    assert_eq!(second["chat"], serde_json::json!(["version 2"]));
    assert_eq!(second["entity_id"], entity_id);

    // A broken edit is rejected with its file and line; the old version keeps working.
    std::fs::write(
        &file,
        "async function probe(bot) {\n  return { version: 3 ;\n}\n",
    )
    .unwrap();
    let rejected = serve.next_event("reload_rejected");
    let problem = rejected["problems"][0].as_str().unwrap();
    assert!(problem.contains("probe.js:2: error:"), "{problem}");
    assert_eq!(serve.run("probe")["result"]["version"], 2);

    // Fixing it makes the new version active.
    std::fs::write(&file, probe(4)).unwrap();
    serve.next_event("reloaded");
    assert_eq!(serve.run("probe")["result"]["version"], 4);

    // New files are picked up and deleted ones go away.
    let extra = skills.path().join("extra.js");
    std::fs::write(
        &extra,
        "async function extra(bot) { return await probe(bot); }\n",
    )
    .unwrap();
    assert_eq!(
        serve.next_event("reloaded")["changed"],
        serde_json::json!(["extra"])
    );
    assert_eq!(serve.run("extra")["result"]["version"], 4);
    std::fs::remove_file(&extra).unwrap();
    serve.next_event("reloaded");
    assert_eq!(serve.run("extra")["error"]["kind"], "unknown_skill");
    // In Voyager's format a call to a missing skill loads, as in Voyager's evaluator, and is a
    // ReferenceError at its line when it runs.
    std::fs::write(
        &extra,
        "async function extra(bot) {\n  return await probeTwo(bot);\n}\n",
    )
    .unwrap();
    serve.next_event("reloaded");
    let failed = serve.run("extra");
    assert_eq!(failed["error"]["kind"], "threw", "{failed}");
    assert_eq!(failed["error"]["line"], 2, "{failed}");
    assert!(
        failed["error"]["message"]
            .as_str()
            .unwrap()
            .contains("probeTwo"),
        "{failed}"
    );
    // In odyssey's format it is a check error: the new file stays out, the rest active.
    std::fs::write(skills.path().join("strict.js"), "skill({ description: \"calls a missing skill\" });\nasync function strict(bot) { return await probeTwo(bot); }\n").unwrap();
    let problem = serve.next_event("reload_rejected")["problems"][0]
        .as_str()
        .unwrap()
        .to_string();
    assert!(
        problem.contains("strict.js:2: error: strict calls probeTwo"),
        "{problem}"
    );
    assert_eq!(serve.run("strict")["error"]["kind"], "unknown_skill");
    assert_eq!(
        serve.run("probe")["entity_id"],
        entity_id,
        "still the first connection"
    );
}

#[test]
fn sighup_and_an_operator_s_private_message_trigger_a_reload_and_spoofers_are_ignored() {
    let server = BundledServer::start().unwrap();
    let skills = skill_folder(&[("probe", &probe(1))]);
    let file = skills.path().join("probe.js");
    let mut serve = Serve::start(
        &["serve"],
        &server,
        skills.path(),
        &[
            "--username",
            "hupper",
            "--operator",
            "boss",
            "--operator-secret",
            "hunter22",
        ],
    );

    std::fs::write(&file, probe(2)).unwrap();
    let status = Command::new("kill")
        .args(["-HUP", &serve.child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    assert_eq!(serve.next_event("reloaded")["cause"], "SIGHUP");
    assert_eq!(serve.run("probe")["result"]["version"], 2);

    let runtime = runtime();
    let intruder = connect(&runtime, &server.address(), "intruder");
    std::fs::write(&file, probe(3)).unwrap();
    // Someone who knows the secret but is not an operator, and someone who joined under the
    // operator's name (the server is in offline mode: it checks no name) without it.
    intruder
        .chat("/msg hupper odyssey hunter22 reload")
        .unwrap();
    let spoofer = connect(&runtime, &server.address(), "boss");
    spoofer.chat("/msg hupper odyssey reload").unwrap();
    spoofer.chat("odyssey reload").unwrap();
    wait_until(
        "each ignored request is logged",
        Duration::from_secs(20),
        || {
            serve.logged("not an operator")
                && serve.logged("without the operator secret")
                && serve.logged("as a private message")
        },
    );
    spoofer.disconnect();
    let boss = connect(&runtime, &server.address(), "boss");
    boss.chat("/msg hupper odyssey hunter22 reload").unwrap();
    // The first reload is the operator's: the others' requests were ignored.
    assert_eq!(serve.next_event("reloaded")["cause"], "chat from boss");
    assert_eq!(serve.run("probe")["result"]["version"], 3);
}

#[test]
fn exec_watch_runs_the_skill_again_after_each_reload() {
    let server = BundledServer::start().unwrap();
    let skills = skill_folder(&[("probe", &probe(1))]);
    let file = skills.path().join("probe.js");
    let mut watching = Serve::start(
        &["exec", "probe", "--watch"],
        &server,
        skills.path(),
        &["--username", "watcher"],
    );
    let first = watching.next_event("run");
    assert_eq!(first["result"]["version"], 1);
    std::fs::write(&file, probe(2)).unwrap();
    watching.next_event("reloaded");
    let again = watching.next_event("run");
    assert_eq!(
        again["result"],
        serde_json::json!({ "version": 2, "calls": 2 })
    );
    assert_eq!(again["entity_id"], first["entity_id"]);
}

#[test]
fn serve_comes_back_after_the_server_restarts_and_runs_what_was_queued() {
    let dir = BundledServer::default_dir();
    let server = BundledServer::start().unwrap();
    let port = server.port();
    let skills = skill_folder(&[("probe", &probe(1))]);
    let mut serve = Serve::start(
        &["serve"],
        &server,
        skills.path(),
        &["--username", "phoenix"],
    );
    let first = serve.run("probe");
    assert_eq!(first["result"]["version"], 1);

    drop(server);
    let lost = serve.next_event("disconnected");
    assert!(
        lost["reason"]
            .as_str()
            .is_some_and(|reason| !reason.is_empty()),
        "{lost}"
    );
    // Asked while the server is down: held in the queue, run once the bot is back.
    serve.send("run probe");
    let server =
        BundledServer::start_on(&dir, agent::session::bundled_server::World::Flat, port).unwrap();
    let back = serve.next_event("reconnected");
    assert!(back["tries"].as_u64().unwrap() >= 1, "{back}");
    let held = serve.next_event("run");
    assert_eq!(held["success"], true, "{held}");
    assert_eq!(held["result"]["version"], 1);
    assert_eq!(
        held["entity_id"], back["entity_id"],
        "on the new connection"
    );
    assert_eq!(serve.run("probe")["result"]["version"], 1);
    drop(serve);
    drop(server);
}

#[test]
fn stop_all_drops_the_queued_runs_and_a_full_queue_refuses_with_why() {
    let server = BundledServer::start().unwrap();
    let skills = skill_folder(&[
        ("probe", &probe(1)),
        (
            "linger",
            "async function linger(bot) { await bot.waitForTicks(100000); }",
        ),
    ]);
    let mut serve = Serve::start(
        &["serve"],
        &server,
        skills.path(),
        &["--username", "queuer"],
    );
    serve.send("run linger");
    // Time for linger to leave the queue and start.
    std::thread::sleep(Duration::from_secs(1));
    for _ in 0..agent::commands::serve::QUEUE + 1 {
        serve.send("run probe");
    }
    serve.send("stop all");
    let mut refused = 0;
    let stopping = loop {
        let line = serve.next();
        match line["event"].as_str() {
            Some("refused") => {
                assert!(
                    line["reason"].as_str().unwrap().contains("waiting already"),
                    "{line}"
                );
                refused += 1;
            }
            Some("stopping") => break line,
            _ => panic!("unexpected before stopping: {line}"),
        }
    };
    assert!(refused >= 1, "a full queue refuses");
    assert_eq!(stopping["queue_dropped"], true);
    // linger was running (and is stopped) or, on a loaded machine, still queued (and dropped):
    // either way no probe ran, each was refused or dropped.
    let mut dropped = Vec::new();
    let mut ran = Vec::new();
    serve.send("run probe");
    loop {
        let line = serve.next();
        match line["event"].as_str() {
            Some("dropped") => dropped.push(line["skill"].as_str().unwrap().to_string()),
            Some("run") if line["skill"] == "linger" => ran.push(line),
            Some("run") => {
                assert_eq!(
                    line["result"]["version"], 1,
                    "a run taken after it runs: {line}"
                );
                break;
            }
            _ => panic!("unexpected after stopping: {line}"),
        }
    }
    if stopping["running"] == true {
        assert_eq!(ran.len(), 1);
        assert_eq!(ran[0]["error"]["kind"], "stopped", "{}", ran[0]);
    } else {
        assert!(ran.is_empty() && dropped.first().is_some_and(|skill| skill == "linger"));
    }
    let probes = dropped.iter().filter(|skill| *skill == "probe").count();
    assert_eq!(
        probes + refused,
        agent::commands::serve::QUEUE + 1,
        "every probe was dropped or refused"
    );
}
