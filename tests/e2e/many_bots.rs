//! Many bots in one `odyssey serve` process (`--bots N`): one azalea swarm, one engine per bot,
//! requests routed by name; a kicked or stuck bot does not touch the others; bots that wait at
//! rest tick once a second, and that tick still finds their ground gone.

use std::collections::HashMap;
use std::time::Duration;

use agent::session::bundled_server::BundledServer;
use protocol::BlockPos;

use crate::support::{Serve, connect, runtime, skill_folder, wait_until};

const BOTS: usize = 10;

/// What every bot runs: it stands a while, then says what it stands on and which other
/// players it sees (the swarm's ECS holds every bot: each must see only what it loaded).
const LOOK: &str = "async function look(bot) {
  await bot.waitForTicks(40);
  const below = bot.blockAt(bot.entity.position.offset(0, -1, 0));
  const players = Object.values(bot.entities)
    .filter((entity) => entity.type === 'player')
    .map((entity) => entity.username);
  return { below: below.name, me: bot.username, players };
}";

#[test]
fn ten_bots_in_one_process_finish_their_skills_while_one_is_kicked_and_one_spins() {
    let server = BundledServer::start().unwrap();
    let skills = skill_folder(&[
        ("look", LOOK),
        (
            "kickMe",
            "async function kickMe(bot) { bot.chat('/kick ' + bot.username); await bot.waitForTicks(200); }",
        ),
        ("spin", "async function spin(bot) { for (;;) {} }"),
    ]);
    let bots = BOTS.to_string();
    let mut serve = Serve::start(
        &["serve"],
        &server,
        skills.path(),
        &["--bots", &bots, "--username", "crew", "--timeout", "15"],
    );
    let mut ready = vec![serve.ready.clone()];
    while ready.len() < BOTS {
        ready.push(serve.next_event("ready"));
    }
    let names: Vec<String> = ready
        .iter()
        .map(|line| line["bot"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(
        names,
        (1..=BOTS).map(|i| format!("crew{i}")).collect::<Vec<_>>()
    );
    let ids: std::collections::HashSet<_> =
        ready.iter().map(|line| line["entity_id"].clone()).collect();
    assert_eq!(ids.len(), BOTS, "one entity per bot: {ready:?}");

    // A run without a bot's name is refused when several are served.
    serve.send("run look");
    let refused = serve.next_event("invalid");
    assert!(
        refused["expected"].as_str().unwrap().contains("@BOT"),
        "{refused}"
    );

    serve.send("run @crew1 kickMe");
    serve.send("run @crew2 spin");
    for name in &names[2..] {
        serve.send(&format!("run @{name} look"));
    }
    let mut runs = HashMap::new();
    let mut kicked = false;
    let mut reconnected = false;
    while runs.len() < BOTS || !kicked {
        let line = serve.next();
        let bot = line["bot"].as_str().unwrap_or_default().to_string();
        match line["event"].as_str() {
            Some("run") => {
                runs.insert(bot, line);
            }
            Some("disconnected") => {
                assert_eq!(bot, "crew1", "{line}");
                kicked = true;
            }
            Some("reconnected") => {
                assert_eq!(bot, "crew1", "{line}");
                reconnected = true;
            }
            _ => {}
        }
    }
    for name in &names[2..] {
        let run = &runs[name];
        assert_eq!(run["success"], true, "{run}");
        assert_eq!(run["result"]["me"], name.as_str(), "{run}");
        assert_eq!(run["result"]["below"], "grass_block", "{run}");
        let seen = run["result"]["players"].as_array().unwrap();
        // They all stand at the spawn: each sees others, loaded into the ECS they share.
        assert!(!seen.is_empty(), "{run}");
        assert!(
            !seen.iter().any(|player| player == name.as_str()),
            "a bot is not among the entities it sees: {run}"
        );
        assert!(
            seen.iter()
                .all(|player| player.as_str().unwrap().starts_with("crew")),
            "{run}"
        );
    }
    let spun = &runs["crew2"];
    assert_eq!(spun["success"], false, "{spun}");
    assert_eq!(spun["error"]["kind"], "timeout", "{spun}");
    assert_eq!(runs["crew1"]["success"], false, "{}", runs["crew1"]);

    // Both come back: the spinning bot runs the next skill at once, the kicked one once it
    // has reconnected on its own (its request waits in its queue meanwhile).
    serve.send("run @crew2 look");
    serve.send("run @crew1 look");
    let mut again = HashMap::new();
    while again.len() < 2 {
        let line = serve.next();
        let bot = line["bot"].as_str().unwrap_or_default().to_string();
        match line["event"].as_str() {
            Some("run") => {
                assert_eq!(line["success"], true, "{line}");
                assert!(bot != "crew1" || reconnected, "{line}");
                again.insert(bot, line);
            }
            Some("reconnected") => {
                assert_eq!(bot, "crew1", "{line}");
                reconnected = true;
            }
            _ => {}
        }
    }
    assert!(again.contains_key("crew1") && again.contains_key("crew2"));

    // `@all` runs on every bot.
    serve.send("run @all look");
    let mut all: Vec<String> = (0..BOTS)
        .map(|_| {
            let run = serve.next_event("run");
            assert_eq!(run["success"], true, "{run}");
            run["bot"].as_str().unwrap().to_string()
        })
        .collect();
    all.sort();
    let mut expected = names.clone();
    expected.sort();
    assert_eq!(all, expected);
}

/// A bot whose swarm rests (no skill runs, it stands still: `protocol::swarm::Pace`) ticks once
/// a second instead of 20 times; the ground dug away under it while it waits, it falls at once
/// all the same, as a client that ticks every 50 ms would.
#[test]
fn a_bot_waiting_at_rest_falls_when_its_ground_is_dug_away() {
    let server = BundledServer::start().unwrap();
    let skills = skill_folder(&[(
        "whereAmI",
        "async function whereAmI(bot) { const at = bot.entity.position; return { x: at.x, y: at.y, z: at.z }; }",
    )]);
    let mut serve = Serve::start(
        &["serve"],
        &server,
        skills.path(),
        &["--username", "rester"],
    );
    let before = serve.run("whereAmI");
    assert_eq!(before["success"], true, "{before}");
    let at = |run: &serde_json::Value, axis: &str| run["result"][axis].as_f64().unwrap();
    let (x, y, z) = (at(&before, "x"), at(&before, "y"), at(&before, "z"));

    // azalea's pace lasts 2 s after a skill; then the swarm rests (its bot stands still).
    let runtime = runtime();
    let operator = connect(&runtime, &server.address(), "operator");
    std::thread::sleep(Duration::from_secs(4));
    // Two layers of the 3x3 under it: whatever edge it stands near, nothing holds it.
    let feet = BlockPos::new(x.floor() as i32, y.floor() as i32, z.floor() as i32);
    for dy in 1..=2 {
        for dx in -1..=1 {
            for dz in -1..=1 {
                let (bx, by, bz) = (feet.x + dx, feet.y - dy, feet.z + dz);
                operator
                    .chat(&format!("/setblock {bx} {by} {bz} air"))
                    .unwrap();
            }
        }
    }
    let below = BlockPos::new(feet.x, feet.y - 2, feet.z);
    wait_until("the ground is dug away", Duration::from_secs(10), || {
        operator
            .block_at(below)
            .unwrap()
            .is_some_and(|block| block.name == "air")
    });
    // Within a second its rest tick finds nothing under it; the fall takes a few ticks more.
    std::thread::sleep(Duration::from_secs(3));
    let after = serve.run("whereAmI");
    assert_eq!(after["success"], true, "{after}");
    assert!(
        at(&after, "y") <= y - 1.5,
        "it fell two blocks while it waited: {before} then {after}"
    );
}
