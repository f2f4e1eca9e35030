//! Live inspection against the test server: every event type reaches a WebSocket viewer from
//! `odyssey serve --inspect` and `odyssey run --inspect`, and the viewer's commands run, stop
//! and reload skills. The page itself is checked in Chromium by `inspector_page`.

use std::io::{BufRead, BufReader};
use std::net::TcpStream;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

use agent::session::bundled_server::BundledServer;
use serde_json::{Value, json};
use tungstenite::{Message, WebSocket};

use crate::support::{Serve, runtime, skill_folder};

/// A WebSocket viewer of the inspector at `page` (`http://HOST:PORT/`).
struct Viewer {
    socket: WebSocket<tungstenite::stream::MaybeTlsStream<TcpStream>>,
    seen: Vec<Value>,
}

impl Viewer {
    fn connect(page: &str) -> Viewer {
        Viewer::at(&format!("{}events", page.replacen("http://", "ws://", 1)))
    }

    /// A viewer of the WebSocket at `url` (`ws://HOST:PORT/events?...`).
    fn at(url: &str) -> Viewer {
        let (socket, _) = tungstenite::connect(url).expect("the inspector takes WebSocket viewers");
        if let tungstenite::stream::MaybeTlsStream::Plain(stream) = socket.get_ref() {
            stream
                .set_read_timeout(Some(Duration::from_secs(120)))
                .unwrap();
        }
        Viewer {
            socket,
            seen: Vec::new(),
        }
    }

    /// The next event; `None` once the bot has gone.
    fn next(&mut self) -> Option<Value> {
        loop {
            match self.socket.read() {
                Ok(Message::Text(text)) => {
                    let event: Value = serde_json::from_str(&text)
                        .unwrap_or_else(|err| panic!("not JSON ({err}): {text}"));
                    self.seen.push(event.clone());
                    return Some(event);
                }
                Ok(_) => continue,
                Err(tungstenite::Error::Io(err))
                    if err.kind() == std::io::ErrorKind::WouldBlock =>
                {
                    panic!("no event for 120 s; seen: {:?}", self.types())
                }
                Err(_) => return None,
            }
        }
    }

    /// Reads until an event of `kind` for which `also` holds.
    fn until(&mut self, kind: &str, also: impl Fn(&Value) -> bool) -> Value {
        while let Some(event) = self.next() {
            if event["type"] == kind && also(&event) {
                return event;
            }
        }
        panic!(
            "the stream ended before a {kind} event; seen: {:?}",
            self.types()
        )
    }

    fn command(&mut self, command: Value) -> Value {
        self.socket
            .send(Message::Text(command.to_string().into()))
            .unwrap();
        self.until("reply", |_| true)
    }

    fn types(&self) -> Vec<String> {
        self.seen
            .iter()
            .map(|event| event["type"].as_str().unwrap_or("?").to_string())
            .collect()
    }
}

fn about_skill<'a>(skill: &'a str) -> impl Fn(&Value) -> bool + 'a {
    move |event| event["skill"] == skill
}

/// Rewrites skill `name` in `dir` (an edit a reload then takes up).
fn write(dir: &Path, name: &str, source: &str) {
    std::fs::write(dir.join(format!("{name}.js")), source).unwrap();
}

#[test]
fn serve_streams_runs_plans_inventory_chat_and_reloads_and_obeys_run_stop_and_reload() {
    let server = BundledServer::start().unwrap();
    let skills = skill_folder(&[
        (
            "say",
            "async function say(bot, text) {\n  bot.chat(text);\n  return text.length;\n}\n",
        ),
        (
            "broken",
            "async function broken(bot) {\n  throw new Error('no pickaxe');\n}\n",
        ),
        (
            "hang",
            "async function hang(bot) {\n  await bot.waitForTicks(1000000);\n}\n",
        ),
    ]);
    let serve = Serve::start(
        &["serve"],
        &server,
        skills.path(),
        &["--username", "inspected", "--inspect", "127.0.0.1:0"],
    );
    let page = serve.ready["inspector"]
        .as_str()
        .expect("ready names the inspector's address")
        .to_string();

    let graph: Value = runtime().block_on(async {
        reqwest::get(format!("{page}graph.json"))
            .await
            .unwrap()
            .json()
            .await
            .unwrap()
    });
    let names: Vec<&str> = graph["skills"]
        .as_array()
        .unwrap()
        .iter()
        .map(|skill| skill["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["broken", "hang", "say"]);

    let mut viewer = Viewer::connect(&page);
    let hello = viewer.next().unwrap();
    assert_eq!(
        (
            hello["type"].as_str(),
            hello["mode"].as_str(),
            hello["skills"].as_u64()
        ),
        (Some("hello"), Some("serve"), Some(3))
    );
    assert_eq!(hello["commands"], json!(["run", "stop", "reload"]));

    let reply = viewer
        .command(json!({"command": "run", "skill": "say", "args": ["hello viewers"], "id": 1}));
    assert_eq!(
        (reply["ok"].as_bool(), reply["id"].as_i64()),
        (Some(true), Some(1)),
        "{reply}"
    );
    let plan = viewer.until("plan", about_skill("say"));
    assert_eq!(plan["steps"][0]["skill"], "say", "{plan}");
    let started = viewer.until("skill_started", about_skill("say"));
    assert_eq!(started["args"], json!(["hello viewers"]));
    let finished = viewer.until("skill_finished", about_skill("say"));
    assert_eq!(finished["result"], 13);
    assert!(finished["seconds"].as_f64().unwrap() > 0.0);
    // The server's echo of the chat line and the inventory sent when the run ended come in
    // either order.
    let (mut inventory, mut chat) = (None, None);
    while inventory.is_none() || chat.is_none() {
        let event = viewer.next().expect("the bot stays connected");
        match event["type"].as_str() {
            Some("inventory") => inventory = Some(event),
            Some("chat")
                if event["message"]
                    .as_str()
                    .is_some_and(|message| message.contains("hello viewers")) =>
            {
                chat = Some(event)
            }
            _ => {}
        }
    }
    assert!(inventory.unwrap()["items"].is_object());
    assert!(chat.unwrap()["seq"].as_u64().unwrap() > plan["seq"].as_u64().unwrap());

    viewer.command(json!({"command": "run", "skill": "broken"}));
    let failed = viewer.until("skill_failed", about_skill("broken"));
    assert_eq!(
        (
            failed["error"]["kind"].as_str(),
            failed["error"]["line"].as_u64()
        ),
        (Some("threw"), Some(2)),
        "{failed}"
    );
    assert!(
        failed["error"]["message"]
            .as_str()
            .unwrap()
            .contains("no pickaxe")
    );

    viewer.command(json!({"command": "run", "skill": "hang"}));
    viewer.until("skill_started", about_skill("hang"));
    let reply = viewer.command(json!({"command": "stop"}));
    assert_eq!(reply["ok"], true, "{reply}");
    let stopped = viewer.until("skill_failed", about_skill("hang"));
    assert_eq!(stopped["error"]["kind"], "stopped", "{stopped}");

    write(
        skills.path(),
        "say",
        "async function say(bot, text) {\n  bot.chat(`${text}!`);\n  return 0;\n}\n",
    );
    assert_eq!(viewer.command(json!({"command": "reload"}))["ok"], true);
    let reload = viewer.until("reload", |_| true);
    assert_eq!(
        (reload["outcome"].as_str(), reload["changed"].clone()),
        (Some("reloaded"), json!(["say"])),
        "{reload}"
    );
    viewer.command(json!({"command": "run", "skill": "say", "args": ["again"]}));
    assert_eq!(
        viewer.until("skill_finished", about_skill("say"))["result"],
        0,
        "the reloaded code ran"
    );
}

/// `serve --bots 2 --inspect`: one port, a stream of its own for each bot (`?bot=NAME`), and a
/// viewer's commands go to the bot it watches.
#[test]
fn serve_with_two_bots_gives_each_its_own_stream_and_commands_on_one_port() {
    let server = BundledServer::start().unwrap();
    let skills = skill_folder(&[(
        "whoami",
        "async function whoami(bot) {\n  await bot.waitForTicks(2);\n  return bot.username;\n}\n",
    )]);
    let mut serve = Serve::start(
        &["serve"],
        &server,
        skills.path(),
        &[
            "--bots",
            "2",
            "--username",
            "pick",
            "--inspect",
            "127.0.0.1:0",
        ],
    );
    let first = serve.ready["inspector"].as_str().unwrap().to_string();
    let second = serve.next_event("ready");
    assert_eq!(second["bot"], "pick2", "{second}");
    assert_eq!(
        second["inspector"],
        format!("{first}?bot=pick2"),
        "{second}"
    );

    let socket = first.replacen("http://", "ws://", 1);
    let mut watching_second = Viewer::at(&format!("{socket}events?bot=pick2"));
    let hello = watching_second.until("hello", |_| true);
    assert_eq!(hello["username"], "pick2", "{hello}");
    assert_eq!(hello["bots"], json!(["pick1", "pick2"]), "{hello}");
    let mut watching_first = Viewer::connect(&first);
    assert_eq!(watching_first.until("hello", |_| true)["username"], "pick1");

    // Each viewer's run is its bot's, and each stream shows only its bot's runs: the first
    // finished run the first viewer sees is pick1's, though pick2's ran before it.
    let reply = watching_second.command(json!({"command": "run", "skill": "whoami"}));
    assert_eq!(reply["ok"], true, "{reply}");
    let finished = watching_second.until("skill_finished", about_skill("whoami"));
    assert_eq!(finished["result"], "pick2", "{finished}");
    assert_eq!(serve.next_event("run")["bot"], "pick2");
    watching_first.command(json!({"command": "run", "skill": "whoami"}));
    let finished = watching_first.until("skill_finished", about_skill("whoami"));
    assert_eq!(finished["result"], "pick1", "{finished}");

    let (status, body) = runtime().block_on(async {
        let response = reqwest::get(format!("{first}graph.json?bot=nobody"))
            .await
            .unwrap();
        (response.status().as_u16(), response.text().await.unwrap())
    });
    assert_eq!(status, 404, "{body}");
    assert!(body.contains("pick1, pick2"), "{body}");
}

#[test]
fn run_streams_the_agents_observations_tasks_choices_and_verdicts() {
    let (mut child, page) = inspected(&[
        "run",
        "--goal",
        "collect 1 dirt",
        "--world",
        "flat",
        "--max-iterations",
        "3",
        "--username",
        "watched",
    ]);
    let mut viewer = Viewer::connect(&page);
    let hello = viewer.until("hello", |_| true);
    assert_eq!(
        (hello["mode"].as_str(), hello["commands"].clone()),
        (Some("run"), json!(["stop"]))
    );
    let observation = viewer.until("observation", |_| true);
    assert_eq!(observation["iteration"], 1);
    assert_eq!(observation["observation"]["status"]["name"], "watched");
    let task = viewer.until("task", |_| true);
    assert!(task["task"].as_str().unwrap().contains("dirt"), "{task}");
    let choice = viewer.until("choice", |_| true);
    let skill = choice["skill"].as_str().unwrap().to_string();
    assert_eq!(choice["chosen_by"], "planner", "{choice}");
    viewer.until("skill_finished", about_skill(&skill));
    let verdict = viewer.until("verdict", |_| true);
    assert_eq!(
        (verdict["success"].as_bool(), verdict["task"].clone()),
        (Some(true), task["task"].clone()),
        "{verdict}"
    );
    let ended = viewer.until("run_ended", |_| true);
    assert_eq!(ended["goal_met"], true, "{ended}");
    assert!(child.wait().unwrap().success());
}

/// `odyssey ARGS... --inspect 127.0.0.1:0` started, and the inspector's page address it
/// prints on stderr.
fn inspected(args: &[&str]) -> (std::process::Child, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_odyssey"))
        .args(args)
        .args(["--inspect", "127.0.0.1:0"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stderr = BufReader::new(child.stderr.take().unwrap())
        .lines()
        .map_while(Result::ok);
    let page = stderr
        .find_map(|line| line.strip_prefix("inspector: ").map(str::to_string))
        .unwrap_or_else(|| panic!("odyssey {} says where its inspector is", args[0]));
    std::thread::spawn(move || stderr.for_each(drop));
    (child, page)
}

#[test]
fn exec_streams_its_one_skill_and_takes_only_stop() {
    let skills = skill_folder(&[(
        "slowSay",
        "async function slowSay(bot) {\n  await bot.waitForTicks(60);\n  bot.chat('done');\n  return 7;\n}\n",
    )]);
    let (mut child, page) = inspected(&[
        "exec",
        "slowSay",
        "--skills",
        skills.path().to_str().unwrap(),
        "--username",
        "once",
    ]);
    let mut viewer = Viewer::connect(&page);
    let hello = viewer.until("hello", |_| true);
    assert_eq!(
        (hello["mode"].as_str(), hello["commands"].clone()),
        (Some("exec"), json!(["stop"]))
    );
    let refused = viewer.command(json!({"command": "reload"}));
    assert!(
        refused["message"]
            .as_str()
            .unwrap()
            .contains("exec takes only stop"),
        "{refused}"
    );
    assert_eq!(
        viewer.until("skill_finished", about_skill("slowSay"))["result"],
        7
    );
    assert!(child.wait().unwrap().success());
}

/// The page in headless Chromium (tests/browser/check-inspector.mjs, with playwright-core):
/// the whole graph drawn, a finished skill in the log, a click on a skill showing its closure;
/// the screenshot is what the README shows.
#[test]
fn inspector_page_shows_the_graph_a_finished_skill_and_a_selected_skills_closure() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let script = root.join("tests/browser/check-inspector.mjs");
    assert!(
        root.join("tests/browser/node_modules/playwright-core")
            .is_dir()
            && Path::new("/usr/bin/chromium").exists(),
        "the browser test needs Chromium and playwright-core: run scripts/setup"
    );
    let server = BundledServer::start().unwrap();
    let skills = Path::new(graph::builtin::DIR);
    let mut serve = Serve::start(
        &["serve"],
        &server,
        skills,
        &["--username", "Odysseus", "--inspect", "127.0.0.1:0"],
    );
    let page = serve.ready["inspector"].as_str().unwrap().to_string();
    let run = serve.run("collectDirt 2");
    assert_eq!(run["success"], true, "{run}");
    let screenshot = Path::new(env!("CARGO_TARGET_TMPDIR")).join("inspector.png");
    let output = Command::new("node")
        .arg(&script)
        .args([
            "--url",
            &page,
            "--skill",
            "craftWoodenPickaxe",
            "--finished",
            "collectDirt",
        ])
        .arg("--screenshot")
        .arg(&screenshot)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "the page check failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let report: Value = serde_json::from_str(stdout.lines().last().unwrap()).unwrap();
    assert_eq!(report["ok"], true);
    assert_eq!(
        report["nodes"].as_u64(),
        Some(skills_in(skills)),
        "{report}"
    );
    assert!(
        report["closure"].as_u64().unwrap() >= 3,
        "craftWoodenPickaxe needs planks, sticks and a table: {report}"
    );
    assert!(std::fs::metadata(&screenshot).unwrap().len() > 10_000);
}

fn skills_in(dir: &Path) -> u64 {
    let (library, _) = graph::Library::load(&[dir.to_path_buf()]).unwrap();
    library.skills.len() as u64
}
