//! Loading and swapping skill files: errors at their lines, Voyager's files, metadata, hot swaps.

use std::sync::Arc;

use engine::fake_backend::FakeBot;
use engine::{Engine, SkillErrorKind, SkillLibrary};
use serde_json::json;

mod support;

use support::{LIMIT, SAY, block_on, result_of, start, start_in, write_skills};

#[test]
fn a_syntax_error_names_the_file_and_line_and_the_rest_of_the_library_runs() {
    let dir = tempfile::tempdir().unwrap();
    write_skills(
        dir.path(),
        &[
            ("good", SAY),
            ("bad", "async function bad(bot) {\n  const = 3;\n}\n"),
        ],
    );
    let library = SkillLibrary::load_dir(dir.path()).unwrap();
    let errors: Vec<_> = library.errors().collect();
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert_eq!(
        errors[0].file,
        std::fs::canonicalize(dir.path()).unwrap().join("bad.js")
    );
    assert_eq!(errors[0].line, 2);
    let engine = Engine::start(Arc::new(FakeBot::new()), library).unwrap();
    assert!(
        block_on(engine.run("say", vec![json!("x")], LIMIT))
            .unwrap()
            .success
    );
    let missing = block_on(engine.run("bad", vec![], LIMIT))
        .unwrap()
        .error
        .unwrap();
    assert_eq!(missing.kind, SkillErrorKind::UnknownSkill);
    assert!(
        missing
            .message
            .contains("its file was left out for its errors")
            && missing.message.contains("bad.js:2: error:"),
        "{}",
        missing.message
    );
}

#[test]
fn a_voyager_file_defines_the_functions_it_holds() {
    let (_bot, engine, _dir) = start(&[(
        "useChest",
        "async function openIt(bot) { return 1; }\nasync function closeIt(bot) { return (await openIt(bot)) + 1; }",
    )]);
    let outcome = block_on(engine.run("closeIt", vec![], LIMIT)).unwrap();
    assert_eq!(outcome.result, json!(2), "{:?}", outcome.error);
}

#[test]
fn declared_metadata_is_readable_from_the_skill() {
    let skill = "skill({ description: \"four sticks\", yields: [{ item: \"stick\", count: 4 }] });\nasync function craftSticks(bot) { return [craftSticks.meta.description, craftSticks.meta.yields[0].count]; }";
    let (_bot, engine, _dir) = start(&[("craftSticks", skill)]);
    let outcome = block_on(engine.run("craftSticks", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.result,
        json!(["four sticks", 4]),
        "{:?}",
        outcome.error
    );
}

#[test]
fn a_swap_changes_the_next_run_and_keeps_global_state() {
    let dir = tempfile::tempdir().unwrap();
    write_skills(
        dir.path(),
        &[
            (
                "count",
                "async function count(bot) { globalThis.calls = (globalThis.calls ?? 0) + 1; return ['v1', calls]; }",
            ),
            ("old", SAY),
        ],
    );
    let engine = start_in(dir.path());
    assert_eq!(
        block_on(engine.run("count", vec![], LIMIT)).unwrap().result,
        json!(["v1", 1])
    );
    std::fs::remove_file(dir.path().join("old.js")).unwrap();
    write_skills(
        dir.path(),
        &[(
            "count",
            "async function count(bot) { globalThis.calls += 1; return ['v2', calls]; }",
        )],
    );
    let changed = block_on(engine.swap(SkillLibrary::load_dir(dir.path()).unwrap())).unwrap();
    assert_eq!(
        changed,
        ["count", "say"],
        "the edited skill and the deleted one"
    );
    assert_eq!(
        block_on(engine.run("count", vec![], LIMIT)).unwrap().result,
        json!(["v2", 2])
    );
    let gone = block_on(engine.run("old", vec![json!("x")], LIMIT)).unwrap();
    assert_eq!(gone.error.unwrap().kind, SkillErrorKind::UnknownSkill);
    assert_eq!(engine.library().names().collect::<Vec<_>>(), ["count"]);
}

#[test]
fn a_swap_whose_code_throws_at_load_keeps_the_old_library() {
    let (engine, swapped) = swap_say("throw new Error('boom');\nasync function say(bot) {}");
    let err = swapped.unwrap_err();
    assert!(err.to_string().contains("boom"), "{err}");
    assert_eq!(
        engine
            .library()
            .graph
            .skill("say")
            .unwrap()
            .free_names
            .len(),
        0
    );
    assert_eq!(
        block_on(engine.run("say", vec![json!("hey")], LIMIT))
            .unwrap()
            .result,
        json!(3)
    );
}

#[test]
fn a_file_that_only_declares_functions_is_evaluated_at_its_first_use() {
    let probe = "async function probe(bot) {
        const before = Object.getOwnPropertyDescriptor(globalThis, 'other');
        const result = await other(bot);
        const after = Object.getOwnPropertyDescriptor(globalThis, 'other');
        return [typeof before.get, result, typeof after.value, other.meta.description];
    }";
    let other = "skill({ description: \"the other one\" });\nasync function other(bot) { return 'other ran'; }";
    let (_bot, engine, _dir) = start(&[("probe", probe), ("other", other)]);
    assert_eq!(
        result_of(&engine, "probe"),
        json!(["function", "other ran", "function", "the other one"]),
        "before its first use the name is a getter; after, the function"
    );
}

#[test]
fn a_swap_removes_a_skill_never_used_and_adds_a_new_one_unevaluated() {
    let dir = tempfile::tempdir().unwrap();
    let probe = "async function probe(bot) {
        const added = Object.getOwnPropertyDescriptor(globalThis, 'fresh');
        return [typeof gone, typeof added.get, await fresh(bot)];
    }";
    write_skills(
        dir.path(),
        &[
            ("probe", probe),
            ("gone", "async function gone(bot) { return 'old'; }"),
        ],
    );
    let engine = start_in(dir.path());
    std::fs::remove_file(dir.path().join("gone.js")).unwrap();
    write_skills(
        dir.path(),
        &[("fresh", "async function fresh(bot) { return 'new'; }")],
    );
    block_on(engine.swap(SkillLibrary::load_dir(dir.path()).unwrap())).unwrap();
    assert_eq!(
        result_of(&engine, "probe"),
        json!(["undefined", "function", "new"]),
        "the removed name reads as nothing; the added one waits for its first use"
    );
    let unknown = block_on(engine.run("gone", vec![], LIMIT)).unwrap();
    assert!(!unknown.success, "{unknown:?}");
}

#[test]
fn a_file_with_code_at_load_is_evaluated_when_the_library_loads() {
    let counter = "globalThis.loadedAt = 'load';\nasync function counter(bot) { return 1; }";
    let probe = "async function probe(bot) { return [globalThis.loadedAt, typeof Object.getOwnPropertyDescriptor(globalThis, 'counter').value]; }";
    let (_bot, engine, _dir) = start(&[("counter", counter), ("probe", probe)]);
    assert_eq!(result_of(&engine, "probe"), json!(["load", "function"]));
}

#[test]
fn a_swap_of_a_file_never_used_runs_its_new_version() {
    let (engine, swapped) = swap_say("async function say(bot, text) { return `v2 ${text}`; }");
    swapped.unwrap();
    let outcome = block_on(engine.run("say", vec![json!("hey")], LIMIT)).unwrap();
    assert_eq!(outcome.result, json!("v2 hey"), "{:?}", outcome.error);
}

/// An engine over `say` (`SAY`), and what swapping in a library whose `say.js` is `source` gave.
fn swap_say(source: &str) -> (Engine, Result<Vec<String>, engine::EngineError>) {
    let dir = tempfile::tempdir().unwrap();
    write_skills(dir.path(), &[("say", SAY)]);
    let engine = start_in(dir.path());
    write_skills(dir.path(), &[("say", source)]);
    let swapped = block_on(engine.swap(SkillLibrary::load_dir(dir.path()).unwrap()));
    (engine, swapped)
}
