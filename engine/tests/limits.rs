//! The engine's limits: time (awaiting, spinning, stopped on request), heap, stack, time at
//! load, and the blocking primitives taken away.

use std::sync::Arc;
use std::time::{Duration, Instant};

use engine::fake_backend::FakeBot;
use engine::{Engine, EngineError, Limits, LoadError, SkillErrorKind, SkillLibrary};
use serde_json::json;

mod support;

use support::{LIMIT, SAY, block_on, start, write_skills};

const STILL_HERE: &str = "async function say(bot) { bot.chat('still here'); return 1; }";
const MARK: &str =
    "async function mark(bot) { globalThis.marked = (globalThis.marked ?? 0) + 1; return marked; }";

/// An engine over `skills` with a 64 MiB heap and one second for a file's top level.
fn start_small(skills: &[(&str, &str)]) -> Result<(Engine, tempfile::TempDir), EngineError> {
    let dir = tempfile::tempdir().unwrap();
    write_skills(dir.path(), skills);
    let library = SkillLibrary::load_dir(dir.path()).unwrap();
    let engine = Engine::start_with(Arc::new(FakeBot::new()), library, small())?;
    Ok((engine, dir))
}

fn small() -> Limits {
    Limits {
        memory: 64 * 1024 * 1024,
        load_time: Duration::from_secs(1),
    }
}

fn assert_still_runs(engine: &Engine) {
    let next = block_on(engine.run("say", vec![], LIMIT)).unwrap();
    assert!(next.success, "{:?}", next.error);
    assert_eq!(next.chat, vec!["still here"]);
}

#[test]
fn a_skill_that_allocates_without_end_fails_alone_and_the_next_one_runs() {
    let hog = "async function hog(bot) { const a = []; for (;;) a.push(new Array(1e5).fill(1)); }";
    let (engine, _dir) = start_small(&[("hog", hog), ("say", STILL_HERE), ("mark", MARK)]).unwrap();
    block_on(engine.run("mark", vec![], LIMIT)).unwrap();
    let outcome = block_on(engine.run("hog", vec![], Duration::from_secs(60))).unwrap();
    let error = outcome.error.expect("the hog fails");
    assert_eq!(error.kind, SkillErrorKind::OutOfMemory, "{error:?}");
    assert!(
        error
            .file
            .as_deref()
            .is_some_and(|file| file.ends_with("hog.js")),
        "{error:?}"
    );
    assert_still_runs(&engine);
    // Its garbage went with it, so the engine kept its JavaScript and the skills' globals.
    let marked = block_on(engine.run("mark", vec![], LIMIT)).unwrap();
    assert_eq!(marked.result, json!(2));
}

#[test]
fn a_skill_that_fills_the_global_scope_gets_a_fresh_engine_after_it() {
    let hoard = "async function hoard(bot) { globalThis.kept = []; for (;;) kept.push(new Array(1e5).fill(1)); }";
    let (engine, _dir) =
        start_small(&[("hoard", hoard), ("say", STILL_HERE), ("mark", MARK)]).unwrap();
    block_on(engine.run("mark", vec![], LIMIT)).unwrap();
    let outcome = block_on(engine.run("hoard", vec![], Duration::from_secs(60))).unwrap();
    assert_eq!(outcome.error.unwrap().kind, SkillErrorKind::OutOfMemory);
    assert_still_runs(&engine);
    // A fresh JavaScript: the hoard and every other global are gone.
    let marked = block_on(engine.run("mark", vec![], LIMIT)).unwrap();
    assert_eq!(marked.result, json!(1));
    let again = block_on(engine.run("hoard", vec![], Duration::from_secs(60))).unwrap();
    assert_eq!(again.error.unwrap().kind, SkillErrorKind::OutOfMemory);
    assert_still_runs(&engine);
}

#[test]
fn deep_recursion_is_a_stack_overflow_at_its_line() {
    let deep = "async function deep(bot) {\n  function down(n) { return down(n + 1) + 1; }\n  return down(0);\n}";
    let (engine, _dir) = start_small(&[("deep", deep), ("say", STILL_HERE)]).unwrap();
    let error = block_on(engine.run("deep", vec![], LIMIT))
        .unwrap()
        .error
        .unwrap();
    assert_eq!(error.kind, SkillErrorKind::StackOverflow, "{error:?}");
    assert_eq!(error.line, Some(2), "{error:?}");
    assert_still_runs(&engine);
}

#[test]
fn atomics_wait_is_refused_rather_than_blocking_the_engine() {
    let wait = "async function wait(bot) { Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0); }";
    let (engine, _dir) = start_small(&[("wait", wait), ("say", STILL_HERE)]).unwrap();
    let started = Instant::now();
    let outcome = block_on(engine.run("wait", vec![], Duration::from_secs(30))).unwrap();
    let error = outcome.error.unwrap();
    assert_eq!(error.kind, SkillErrorKind::Threw);
    assert!(
        error.message.contains("Atomics.wait is not available"),
        "{error:?}"
    );
    assert!(
        started.elapsed() < Duration::from_secs(30),
        "refused, not timed out"
    );
    assert_still_runs(&engine);
}

#[test]
fn a_file_that_spins_at_load_is_refused_with_its_file_and_line() {
    let spin =
        "async function spin(bot) { return 1; }\n\nlet ticks = 0;\nwhile (true) { ticks++; }\n";
    let started = Instant::now();
    let Err(EngineError::Load(LoadError::Script {
        path,
        line,
        message,
        ..
    })) = start_small(&[("spin", spin), ("say", STILL_HERE)])
    else {
        panic!("the engine started on a file that never finishes loading");
    };
    assert!(path.ends_with("spin.js"), "{path:?}");
    assert_eq!(line, 3, "the first statement that runs at load");
    assert!(message.contains("did not finish within 1.0 s"), "{message}");
    assert!(started.elapsed() < Duration::from_secs(20));
}

#[test]
fn a_reload_that_spins_at_load_keeps_the_running_library() {
    let (engine, dir) = start_small(&[("say", STILL_HERE)]).unwrap();
    let spin = "async function say(bot) { return 2; }\nfor (;;) {}\n";
    write_skills(dir.path(), &[("say", spin)]);
    let library = SkillLibrary::load_dir(dir.path()).unwrap();
    let Err(EngineError::Load(LoadError::Script { line, .. })) = block_on(engine.swap(library))
    else {
        panic!("a spinning reload was taken");
    };
    assert_eq!(line, 2);
    let next = block_on(engine.run("say", vec![], LIMIT)).unwrap();
    assert_eq!(next.result, json!(1), "the old say still runs");
}

#[test]
fn a_skill_awaiting_forever_is_stopped_and_the_next_one_runs() {
    let hang = "async function hang(bot) { bot.chat('waiting'); await bot.waitForTicks(1000000); }";
    let (bot, engine, _dir) = start(&[("hang", hang), ("say", SAY)]);
    let outcome = block_on(engine.run("hang", vec![], Duration::from_millis(300))).unwrap();
    assert_eq!(outcome.error.unwrap().kind, SkillErrorKind::Timeout);
    assert_eq!(outcome.chat, vec!["waiting"]);
    assert_eq!(bot.stops(), 1, "the bot is told to stop what it was doing");
    assert_eq!(
        bot.acting(),
        (0, 1),
        "and that no skill acts on it any more"
    );
    let next = block_on(engine.run("say", vec![json!("after")], LIMIT)).unwrap();
    assert!(next.success, "{:?}", next.error);
    assert_eq!(bot.acting(), (0, 2));
}

#[test]
fn a_busy_loop_is_stopped_and_the_next_skill_runs() {
    let spin = "async function spin(bot) { bot.chat('spinning'); while (true) {} }";
    let spin_later = "async function spinLater(bot) { await bot.waitForTicks(1); for (;;) {} }";
    let (bot, engine, _dir) = start(&[("spin", spin), ("spinLater", spin_later), ("say", SAY)]);
    for (runs, skill) in [(2, "spin"), (4, "spinLater")] {
        let outcome = block_on(engine.run(skill, vec![], Duration::from_millis(300))).unwrap();
        assert_eq!(
            outcome.error.unwrap().kind,
            SkillErrorKind::Timeout,
            "{skill}"
        );
        let next = block_on(engine.run("say", vec![json!("still here")], LIMIT)).unwrap();
        assert!(next.success, "after {skill}: {:?}", next.error);
        assert_eq!(next.chat, vec!["still here"]);
        assert_eq!(bot.acting(), (0, runs), "each run said to start and to end");
    }
}

/// Calls `engine.stop()` from another thread once the skill has said something, so the stop
/// lands while it runs.
fn stop_once_running(engine: &Arc<Engine>, bot: &Arc<FakeBot>) -> std::thread::JoinHandle<bool> {
    let (engine, bot) = (engine.clone(), bot.clone());
    std::thread::spawn(move || {
        while bot.said().is_empty() {
            std::thread::sleep(Duration::from_millis(5));
        }
        engine.stop()
    })
}

#[test]
fn a_stopped_skill_fails_as_stopped_whether_awaiting_or_spinning_and_the_next_runs() {
    let hang = "async function hang(bot) { bot.chat('waiting'); await bot.waitForTicks(1000000); }";
    let spin = "async function spin(bot) { bot.chat('spinning'); while (true) {} }";
    for (name, source) in [("hang", hang), ("spin", spin)] {
        let (bot, engine, _dir) = start(&[(name, source), ("say", SAY)]);
        let engine = Arc::new(engine);
        assert!(!engine.stop(), "nothing runs yet");
        let stopper = stop_once_running(&engine, &bot);
        let outcome = block_on(engine.run(name, vec![], LIMIT)).unwrap();
        assert!(stopper.join().unwrap(), "{name}: stop found the run");
        let error = outcome.error.unwrap();
        assert_eq!(
            error.kind,
            SkillErrorKind::Stopped,
            "{name}: {}",
            error.message
        );
        assert!(outcome.elapsed < LIMIT, "{name} stopped before its limit");
        assert_eq!(
            bot.stops(),
            1,
            "{name}: the bot is told to stop what it was doing"
        );
        let next = block_on(engine.run("say", vec![json!("after")], LIMIT)).unwrap();
        assert!(next.success, "after {name}: {:?}", next.error);
    }
}
