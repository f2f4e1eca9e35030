//! The DAG on small libraries: checks, plans and exports.

use std::path::PathBuf;

use graph::{
    DEFAULT_MAX_DEPTH, ExportFormat, Inventory, Library, PlanError, Problem, Selection, SkillGraph,
};

/// A library from (file name, source) pairs, with the problems loading and building found.
fn build(files: &[(&str, &str)]) -> (SkillGraph, Vec<Problem>) {
    let mut library = Library::default();
    let mut problems = Vec::new();
    for (name, source) in files {
        library.add_file(
            PathBuf::from(format!("/skills/{name}")),
            source.to_string(),
            &Default::default(),
            &mut problems,
        );
    }
    let (graph, more) = SkillGraph::build(library);
    problems.extend(more);
    (graph, problems)
}

fn errors(problems: &[Problem]) -> Vec<String> {
    problems
        .iter()
        .filter(|p| p.is_error())
        .map(ToString::to_string)
        .collect()
}

/// A skill file that requires each (item, provider) pair, keeping the ones marked.
fn provider(name: &str, yields: &str, requires: &[(&str, u32, &str, bool)]) -> String {
    let requires: Vec<String> = requires
        .iter()
        .map(|(item, count, via, keep)| {
            format!("{{ item: \"{item}\", count: {count}, via: \"{via}\", keep: {keep} }}")
        })
        .collect();
    let yields = if yields.is_empty() {
        String::new()
    } else {
        format!("yields: [{{ item: \"{yields}\" }}],")
    };
    format!(
        "skill({{ {yields} requires: [{}] }});\nasync function {name}(bot) {{}}\n",
        requires.join(", ")
    )
}

fn fixture() -> SkillGraph {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/chain");
    let (library, problems) = Library::load(&[dir]).unwrap();
    assert!(problems.is_empty(), "{problems:?}");
    let (graph, problems) = SkillGraph::build(library);
    assert!(errors(&problems).is_empty(), "{problems:?}");
    graph
}

#[test]
fn a_cycle_is_an_error_that_prints_it_with_the_files() {
    let a = provider("a", "x", &[("y", 1, "b", false)]);
    let b = provider("b", "y", &[("z", 1, "c", false)]);
    let c = provider("c", "z", &[("x", 1, "a", false)]);
    let (graph, problems) = build(&[("a.js", &a), ("b.js", &b), ("c.js", &c)]);
    let errors = errors(&problems);
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(errors[0].starts_with("/skills/a.js:2: error: dependency cycle: a -> b -> c -> a; in a (/skills/a.js:2), b (/skills/b.js:2), c (/skills/c.js:2)"), "{}", errors[0]);
    let planned = graph.plan("a", &Inventory::default(), DEFAULT_MAX_DEPTH);
    assert_eq!(
        planned,
        Err(PlanError::Cycle {
            chain: vec!["a".into(), "b".into(), "c".into(), "a".into()]
        })
    );
}

#[test]
fn a_cycle_through_body_calls_is_found_too() {
    let (_, problems) = build(&[
        ("a.js", "async function a(bot) { await b(bot); }\n"),
        ("b.js", "async function b(bot) { await a(bot); }\n"),
    ]);
    assert!(
        errors(&problems)[0].contains("dependency cycle: a -> b -> a"),
        "{problems:?}"
    );
}

#[test]
fn a_missing_provider_is_an_error_at_its_line_with_the_closest_names() {
    let table = provider("craftCraftingTable", "crafting_table", &[]);
    let pickaxe = "skill({\n  requires: [\n    { item: \"crafting_table\", via: \"craftCraftingTabel\" },\n  ],\n});\nasync function craftPickaxe(bot) {}\n";
    let (graph, problems) = build(&[
        ("craftCraftingTable.js", &table),
        ("craftPickaxe.js", pickaxe),
    ]);
    assert_eq!(
        errors(&problems),
        [
            "/skills/craftPickaxe.js:3: error: craftPickaxe requires crafting_table via craftCraftingTabel, which is not a skill; did you mean craftCraftingTable?"
        ]
    );
    let planned = graph
        .plan("craftPickaxe", &Inventory::default(), DEFAULT_MAX_DEPTH)
        .unwrap_err();
    assert_eq!(
        planned.to_string(),
        "craftPickaxe: the prerequisite craftCraftingTabel is not a skill; did you mean craftCraftingTable?"
    );
}

#[test]
fn calling_an_unknown_function_is_an_error_at_the_call() {
    let (_, problems) = build(&[
        ("mineBlock.js", "async function mineBlock(bot, name) {}\n"),
        (
            "mineTwo.js",
            "skill({});\nasync function mineTwo(bot) {\n  setTimeout(() => {}, 1);\n  await mineBlok(bot, \"stone\");\n}\n",
        ),
    ]);
    assert_eq!(
        errors(&problems),
        [
            "/skills/mineTwo.js:4: error: mineTwo calls mineBlok, which is neither a skill nor a global function; did you mean mineBlock?"
        ]
    );
}

#[test]
fn in_voyager_format_an_unknown_call_is_a_note_as_it_throws_only_when_reached() {
    let (graph, problems) = build(&[
        (
            "smeltAllRawIron.js",
            "async function smeltAllRawIron(bot) {}\n",
        ),
        (
            "smeltOres.js",
            "async function smeltOres(bot, gold) {\n  if (gold) await smeltAllRawgold(bot);\n  await smeltAllRawIron(bot);\n}\n",
        ),
    ]);
    assert_eq!(errors(&problems), Vec::<String>::new());
    let note = problems
        .iter()
        .find(|p| p.message.contains("smeltAllRawgold"))
        .expect("a note")
        .to_string();
    assert!(
        note.starts_with(
            "/skills/smeltOres.js:2: note: smeltOres calls smeltAllRawgold, which is neither"
        ),
        "{note}"
    );
    assert!(
        note.contains("(a ReferenceError if that line runs)"),
        "{note}"
    );
    assert_eq!(
        graph
            .dependencies("smeltOres")
            .iter()
            .map(|(skill, _)| skill.name.as_str())
            .collect::<Vec<_>>(),
        ["smeltAllRawIron"]
    );
}

#[test]
fn a_later_definition_replaces_an_earlier_one_in_voyager_format_but_not_in_odyssey_format() {
    let (graph, problems) = build(&[
        (
            "primitive/equipArmor.js",
            "async function equipArmor(bot) { return 1; }\n",
        ),
        (
            "compositional/equipArmor.js",
            "async function equipArmor(bot) { return 2; }\n",
        ),
    ]);
    assert_eq!(errors(&problems), Vec::<String>::new());
    let note = problems
        .iter()
        .find(|p| !p.is_error())
        .expect("a note")
        .to_string();
    assert_eq!(
        note,
        "/skills/compositional/equipArmor.js:1: note: equipArmor is defined again here; this definition replaces the one at /skills/primitive/equipArmor.js:1"
    );
    assert_eq!(
        graph.skill("equipArmor").unwrap().file,
        PathBuf::from("/skills/compositional/equipArmor.js")
    );

    let strict = provider("craftTable", "crafting_table", &[]);
    let (graph, problems) = build(&[("a/craftTable.js", &strict), ("b/craftTable.js", &strict)]);
    assert_eq!(
        errors(&problems),
        [
            "/skills/b/craftTable.js:2: error: craftTable is already defined at /skills/a/craftTable.js:2"
        ]
    );
    assert_eq!(
        graph.skill("craftTable").unwrap().file,
        PathBuf::from("/skills/a/craftTable.js")
    );
}

#[test]
fn a_syntax_error_names_the_file_and_line_and_the_other_skills_still_load() {
    let (graph, problems) = build(&[
        ("good.js", "async function good(bot) {}\n"),
        ("broken.js", "async function broken(bot) {\n  if (\n}\n"),
    ]);
    let errors = errors(&problems);
    assert!(
        errors[0].starts_with("/skills/broken.js:3: error: column"),
        "{errors:?}"
    );
    assert!(graph.skill("good").is_some() && graph.skill("broken").is_none());
}

#[test]
fn a_diamond_runs_the_shared_prerequisite_once() {
    // top needs a and b; both need the table, which is kept, so one serves both.
    let table = provider("table", "crafting_table", &[]);
    let a = provider("a", "x", &[("crafting_table", 1, "table", true)]);
    let b = provider("b", "y", &[("crafting_table", 1, "table", true)]);
    let top = provider("top", "", &[("x", 1, "a", false), ("y", 1, "b", false)]);
    let (graph, problems) = build(&[
        ("table.js", &table),
        ("a.js", &a),
        ("b.js", &b),
        ("top.js", &top),
    ]);
    assert!(errors(&problems).is_empty(), "{problems:?}");
    let plan = graph
        .plan("top", &Inventory::default(), DEFAULT_MAX_DEPTH)
        .unwrap();
    let steps: Vec<(&str, u32)> = plan
        .steps
        .iter()
        .map(|s| (s.skill.as_str(), s.runs))
        .collect();
    assert_eq!(steps, [("table", 1), ("a", 1), ("b", 1), ("top", 1)]);
    assert_eq!(plan.steps[0].chain, ["top", "a", "table"]);
}

#[test]
fn consumed_items_are_summed_over_consumers_and_the_provider_runs_once() {
    let plan = fixture()
        .plan("craftPickaxe", &Inventory::default(), DEFAULT_MAX_DEPTH)
        .unwrap();
    // 3 planks for the pickaxe + 4 for the table = 7, so two batches of four planks, from two logs.
    let steps: Vec<(&str, u32)> = plan
        .steps
        .iter()
        .map(|s| (s.skill.as_str(), s.runs))
        .collect();
    assert_eq!(
        steps,
        [
            ("mineLog", 2),
            ("craftPlanks", 2),
            ("craftTable", 1),
            ("craftPickaxe", 1)
        ]
    );
    assert_eq!(
        plan.to_string(),
        " 1. mineLog(2)  for 2 *_log (have 0)  <- craftPlanks\n 2. craftPlanks(2)  for 7 *_planks (have 0)  <- craftTable\n 3. craftTable  for 1 crafting_table (have 0)  <- craftPickaxe\n 4. craftPickaxe\n"
    );
}

#[test]
fn requirements_already_met_are_skipped_with_their_providers() {
    let inventory: Inventory = [("crafting_table", 1), ("birch_planks", 3)]
        .into_iter()
        .collect();
    let plan = fixture()
        .plan("craftPickaxe", &inventory, DEFAULT_MAX_DEPTH)
        .unwrap();
    assert_eq!(plan.steps.len(), 1, "{plan}");
    let inventory: Inventory = [("birch_planks", 3)].into_iter().collect();
    let steps: Vec<String> = fixture()
        .plan("craftPickaxe", &inventory, DEFAULT_MAX_DEPTH)
        .unwrap()
        .steps
        .into_iter()
        .map(|s| s.skill)
        .collect();
    assert_eq!(
        steps,
        ["mineLog", "craftPlanks", "craftTable", "craftPickaxe"]
    );
}

#[test]
fn depth_is_bounded() {
    let files: Vec<(String, String)> = (0..30)
        .map(|i| {
            (
                format!("s{i}.js"),
                provider(
                    &format!("s{i}"),
                    &format!("item{i}"),
                    &[(&format!("item{}", i + 1), 1, &format!("s{}", i + 1), false)],
                ),
            )
        })
        .chain(std::iter::once((
            "s30.js".to_string(),
            provider("s30", "item30", &[]),
        )))
        .collect();
    let files: Vec<(&str, &str)> = files
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect();
    let (graph, problems) = build(&files);
    assert!(errors(&problems).is_empty(), "{problems:?}");
    match graph.plan("s0", &Inventory::default(), 10) {
        Err(PlanError::TooDeep { limit: 10, chain }) => assert_eq!(chain.len(), 11),
        other => panic!("{other:?}"),
    }
    assert_eq!(
        graph
            .plan("s0", &Inventory::default(), 40)
            .unwrap()
            .steps
            .len(),
        31
    );
}

#[test]
fn an_unprovided_requirement_reports_the_chain() {
    let top = provider("top", "", &[("x", 1, "mid", false)]);
    let mid = "skill({ yields: [{ item: \"x\" }], requires: [{ item: \"coal\", count: 2 }] });\nasync function mid(bot) {}\n";
    let (graph, _) = build(&[("top.js", &top), ("mid.js", mid)]);
    let error = graph
        .plan("top", &Inventory::default(), DEFAULT_MAX_DEPTH)
        .unwrap_err();
    assert_eq!(
        error.to_string(),
        "top -> mid: needs 2 coal (has 0) and no skill is declared to provide it"
    );
}

#[test]
fn declared_and_called_edges_that_disagree_are_noted() {
    let (_, problems) = fixture_with_extra(
        "craftLazy.js",
        "skill({ requires: [{ item: \"oak_log\", via: \"mineLog\" }] });\nasync function craftLazy(bot) {\n  await craftTable(bot);\n}\n",
    );
    let notes: Vec<String> = problems
        .iter()
        .filter(|p| !p.is_error())
        .map(ToString::to_string)
        .collect();
    assert!(
        notes
            .iter()
            .any(|n| n.contains("craftLazy declares mineLog as a provider but never calls it")),
        "{notes:?}"
    );
    assert!(notes.iter().any(|n| n.contains("craftLazy.js:3: note: craftLazy calls craftTable, which yields items, without declaring it")), "{notes:?}");
}

fn fixture_with_extra(name: &str, source: &str) -> (SkillGraph, Vec<Problem>) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/chain");
    let (mut library, mut problems) = Library::load(&[dir]).unwrap();
    library.add_file(
        PathBuf::from(format!("/skills/{name}")),
        source.to_string(),
        &Default::default(),
        &mut problems,
    );
    let (graph, more) = SkillGraph::build(library);
    problems.extend(more);
    (graph, problems)
}

#[test]
fn reverse_closure_lists_what_depends_on_a_skill() {
    let graph = fixture();
    let selection = Selection {
        skill: Some("mineLog".into()),
        reverse: true,
    };
    assert_eq!(
        graph.export(ExportFormat::Tree, &selection),
        "mineLog\n  craftPlanks\n    craftPickaxe\n    craftTable\n      craftPickaxe\n"
    );
}

/// Compares with the committed file; `UPDATE_GOLDEN=1` rewrites it.
fn golden(name: &str, actual: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, actual).unwrap();
    }
    let expected =
        std::fs::read_to_string(&path).unwrap_or_else(|err| panic!("{}: {err}", path.display()));
    assert_eq!(
        actual,
        expected,
        "{} differs; UPDATE_GOLDEN=1 rewrites it",
        path.display()
    );
}

#[test]
fn dot_output_matches_the_golden_file() {
    golden(
        "chain.dot",
        &fixture().export(ExportFormat::Dot, &Selection::default()),
    );
}

#[test]
fn json_output_matches_the_golden_file() {
    golden(
        "chain.json",
        &fixture().export(ExportFormat::Json, &Selection::default()),
    );
}

#[test]
fn mermaid_output_of_one_closure() {
    let selection = Selection {
        skill: Some("craftTable".into()),
        reverse: false,
    };
    assert_eq!(
        fixture().export(ExportFormat::Mermaid, &selection),
        "graph LR\n  craftItem\n  craftPlanks\n  craftTable\n  mineBlock\n  mineLog\n  craftPlanks -.-> craftItem\n  craftPlanks --> mineLog\n  craftTable -.-> craftItem\n  craftTable --> craftPlanks\n  mineLog -.-> mineBlock\n"
    );
}

#[test]
fn one_item_serves_per_runs() {
    let coal = provider("getCoal", "coal", &[]);
    let smelt = "skill({ yields: [{ item: \"iron_ingot\" }], batch: true, requires: [{ item: \"coal\", via: \"getCoal\", per: 8 }] });\nasync function smelt(bot, n) {}\n";
    let top = provider("top", "", &[("iron_ingot", 9, "smelt", false)]);
    let (graph, problems) = build(&[("getCoal.js", &coal), ("smelt.js", smelt), ("top.js", &top)]);
    assert!(errors(&problems).is_empty(), "{problems:?}");
    let plan = graph
        .plan("top", &Inventory::default(), DEFAULT_MAX_DEPTH)
        .unwrap();
    let steps: Vec<(&str, u32)> = plan
        .steps
        .iter()
        .map(|s| (s.skill.as_str(), s.runs))
        .collect();
    // Nine smelts burn two coal: one per eight.
    assert_eq!(steps, [("getCoal", 2), ("smelt", 9), ("top", 1)]);
}

#[test]
fn overlapping_patterns_for_one_provider_add_up() {
    // Torches want "coal or charcoal", the furnace step wants "coal": both come from mineCoal.
    let (graph, problems) = build(&[
        (
            "mineCoal.js",
            "skill({ yields: [{ item: \"coal\" }], batch: true });\nasync function mineCoal(bot, n) {}\n",
        ),
        (
            "craftTorch.js",
            "skill({ yields: [{ item: \"torch\", count: 4 }], requires: [{ item: [\"coal\", \"charcoal\"], via: \"mineCoal\" }] });\nasync function craftTorch(bot) {}\n",
        ),
        (
            "smeltOre.js",
            "skill({ yields: [{ item: \"ingot\" }], requires: [{ item: \"coal\", via: \"mineCoal\" }, { item: \"torch\", via: \"craftTorch\" }] });\nasync function smeltOre(bot) {}\n",
        ),
    ]);
    assert!(errors(&problems).is_empty(), "{problems:?}");
    let plan = graph
        .plan("smeltOre", &Inventory::default(), DEFAULT_MAX_DEPTH)
        .unwrap();
    let steps: Vec<(&str, u32)> = plan
        .steps
        .iter()
        .map(|s| (s.skill.as_str(), s.runs))
        .collect();
    // The provider runs first (the torch needs it too), once, for both coals.
    assert_eq!(steps, [("mineCoal", 2), ("craftTorch", 1), ("smeltOre", 1)]);
}

#[test]
fn bot_members_the_api_lacks_are_errors_at_their_line() {
    let body = "async function flyAway(bot) {\n  bot.chat(\"up\");\n  await bot.fly();\n  await bot.pathfinder.gotoo(null);\n  bot.entity.position.y;\n}\n";
    let (graph, _) = build(&[("flyAway.js", &format!("skill({{}});\n{body}"))]);
    let api: graph::BotApi = serde_json::from_str(r#"{ "chat": null, "entity": null, "pathfinder": ["goto", "setGoal", "stop"], "fish": null }"#).unwrap();
    let problems: Vec<String> = api
        .check(&graph.library)
        .iter()
        .map(ToString::to_string)
        .collect();
    assert_eq!(
        problems,
        [
            "/skills/flyAway.js:4: error: flyAway uses bot.fly, which the bot API does not have",
            "/skills/flyAway.js:5: error: flyAway uses bot.pathfinder.gotoo, which the bot API does not have; did you mean bot.pathfinder.goto?",
        ]
    );
    // In Voyager's format the same uses are notes: they fail only where they run, and a skill
    // may keep state of its own on the bot.
    let (graph, _) = build(&[("flyAway.js", body)]);
    let problems: Vec<String> = api
        .check(&graph.library)
        .iter()
        .map(ToString::to_string)
        .collect();
    assert_eq!(
        problems,
        [
            "/skills/flyAway.js:3: note: flyAway uses bot.fly, which the bot API does not have (undefined unless the skill sets it)",
            "/skills/flyAway.js:4: note: flyAway uses bot.pathfinder.gotoo, which the bot API does not have (undefined unless the skill sets it); did you mean bot.pathfinder.goto?",
        ]
    );
}
