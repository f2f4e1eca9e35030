//! What the engine's tests share: an engine over skill files on the in-memory bot.

#![allow(dead_code)]

use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use engine::fake_backend::FakeBot;
use engine::{Engine, SkillLibrary};

pub const LIMIT: Duration = Duration::from_secs(5);

/// A skill that says its argument and returns its length.
pub const SAY: &str = "async function say(bot, text) { bot.chat(text); return text.length; }";

pub fn write_skills(dir: &Path, skills: &[(&str, &str)]) {
    for (name, source) in skills {
        std::fs::write(dir.join(format!("{name}.js")), source).unwrap();
    }
}

pub fn start(skills: &[(&str, &str)]) -> (Arc<FakeBot>, Engine, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    write_skills(dir.path(), skills);
    let bot = Arc::new(FakeBot::new());
    let engine = Engine::start(bot.clone(), SkillLibrary::load_dir(dir.path()).unwrap()).unwrap();
    (bot, engine, dir)
}

/// An engine on a new fake bot over the skill files of `dir`.
pub fn start_in(dir: &Path) -> Engine {
    Engine::start(
        Arc::new(FakeBot::new()),
        SkillLibrary::load_dir(dir).unwrap(),
    )
    .unwrap()
}

/// What `skill` returns when run without arguments; the test fails with its error if it has one.
pub fn result_of(engine: &Engine, skill: &str) -> serde_json::Value {
    let outcome = block_on(engine.run(skill, vec![], LIMIT)).unwrap();
    assert!(outcome.error.is_none(), "{skill}: {:?}", outcome.error);
    outcome.result
}

pub fn block_on<T>(future: impl std::future::Future<Output = T>) -> T {
    tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap()
        .block_on(future)
}

/// A living entity on the x axis with 20 health, as the fake bot's world holds them.
pub fn mob(id: i32, name: &str, x: f64) -> protocol::EntityInfo {
    protocol::EntityInfo {
        id,
        uuid: None,
        name: name.into(),
        username: None,
        position: protocol::Vec3 { x, y: 0.0, z: 0.0 },
        velocity: protocol::Vec3::default(),
        health: Some(20.0),
        item: None,
        biting: None,
    }
}

/// The events `engine` emits from now on, as JSON.
pub fn record_events(engine: &Engine) -> Arc<std::sync::Mutex<Vec<serde_json::Value>>> {
    let seen = Arc::new(std::sync::Mutex::new(Vec::new()));
    let sink = seen.clone();
    engine.on_event(move |event| {
        sink.lock()
            .unwrap()
            .push(serde_json::to_value(event).unwrap())
    });
    seen
}
