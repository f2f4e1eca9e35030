//! Hot reload in `odyssey serve`: skill files rewritten while the bot stays connected.

use std::process::Command;
use std::time::Duration;

use agent::bundled_server::BundledServer;

use crate::support::{Serve, connect, runtime};

fn probe(version: u32) -> String {
    format!(
        "async function probe(bot) {{\n  globalThis.calls = (globalThis.calls ?? 0) + 1;\n  bot.chat(\"version {version}\");\n  return {{ version: {version}, calls }};\n}}\n"
    )
}

#[test]
fn edits_take_effect_on_the_next_call_without_a_reconnect() {
    let server = BundledServer::start().unwrap();
    let skills = tempfile::tempdir().unwrap();
    let file = skills.path().join("probe.js");
    std::fs::write(&file, probe(1)).unwrap();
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
fn sighup_and_an_operator_in_chat_trigger_a_reload() {
    let server = BundledServer::start().unwrap();
    let skills = tempfile::tempdir().unwrap();
    let file = skills.path().join("probe.js");
    std::fs::write(&file, probe(1)).unwrap();
    let mut serve = Serve::start(
        &["serve"],
        &server,
        skills.path(),
        &["--username", "hupper", "--operator", "boss"],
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
    let boss = connect(&runtime, &server.address(), "boss");
    std::fs::write(&file, probe(3)).unwrap();
    intruder.chat("odyssey reload").unwrap();
    std::thread::sleep(Duration::from_millis(500));
    boss.chat("odyssey reload").unwrap();
    // The first reload is the operator's: the intruder's request was ignored.
    assert_eq!(serve.next_event("reloaded")["cause"], "chat from boss");
    assert_eq!(serve.run("probe")["result"]["version"], 3);
}

#[test]
fn exec_watch_runs_the_skill_again_after_each_reload() {
    let server = BundledServer::start().unwrap();
    let skills = tempfile::tempdir().unwrap();
    let file = skills.path().join("probe.js");
    std::fs::write(&file, probe(1)).unwrap();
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
