//! Voyager's and Odyssey's library layouts found from the folder given, with their
//! descriptions, on the fixtures in `tests/fixtures/libraries/`.

use std::path::{Path, PathBuf};

use graph::{Format, LayoutKind};

fn fixture(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures/libraries")
        .join(path)
}

fn load(dirs: &[&str]) -> graph::Loaded {
    let dirs: Vec<PathBuf> = dirs.iter().map(|dir| fixture(dir)).collect();
    graph::load(&dirs, &|_| None).unwrap()
}

#[test]
fn an_odyssey_skill_root_is_found_with_both_code_folders_and_its_descriptions() {
    let loaded = load(&["control_primitives", "odyssey/skill"]);
    let errors: Vec<String> = loaded
        .problems
        .iter()
        .filter(|p| p.is_error())
        .map(ToString::to_string)
        .collect();
    assert_eq!(errors, Vec::<String>::new());
    let [primitives, odyssey] = &loaded.sources[..] else {
        panic!("{:?}", loaded.sources)
    };
    assert_eq!(primitives.layout.kind, LayoutKind::Folder);
    assert_eq!((primitives.skills, primitives.described), (9, 0));
    assert_eq!(odyssey.layout.kind, LayoutKind::OdysseyRoot);
    assert_eq!(
        odyssey
            .layout
            .code_dirs
            .iter()
            .map(|dir| dir.file_name().unwrap().to_str().unwrap())
            .collect::<Vec<_>>(),
        ["primitive", "compositional"]
    );
    // 17 compositional skills and findPlaceNearby; equipArmor, in both folders, counts once.
    assert_eq!((odyssey.skills, odyssey.described), (18, 17));
    assert_eq!(
        odyssey.formats.iter().copied().collect::<Vec<_>>(),
        [Format::Voyager]
    );
    let line = odyssey.to_string();
    assert!(line.starts_with("18 skills from ") && line.contains("(an Odyssey skill/ root: primitive/, compositional/; voyager format), descriptions found for 17"), "{line}");

    let graph = &loaded.graph;
    // description/NAME.txt as it is; skills.json's without its "Name: ...; Description:" prefix.
    assert_eq!(
        graph.skill("craftFurnace").unwrap().meta.description,
        "Craft a furnace from eight cobblestone at a crafting table."
    );
    assert_eq!(
        graph.skill("mineOreDeep").unwrap().meta.description,
        "Dig down to the given depth and mine count blocks of the named ores."
    );
    // The later folder's equipArmor is the one that stays, with a note naming both files.
    assert!(
        graph
            .skill("equipArmor")
            .unwrap()
            .file
            .ends_with("compositional/equipArmor.js")
    );
    let notes: Vec<String> = loaded
        .problems
        .iter()
        .filter(|p| !p.is_error())
        .map(ToString::to_string)
        .collect();
    assert!(notes.iter().any(|n| n.contains("compositional/equipArmor.js:3: note: equipArmor is defined again here; this definition replaces the one at ") && n.ends_with("primitive/equipArmor.js:3")), "{notes:#?}");
    assert!(
        notes.iter().any(|n| n.contains(
            "smeltRawIron calls smeltRawGlod, which is neither a skill nor a global function"
        ) && n.contains("(a ReferenceError if that line runs)")),
        "{notes:#?}"
    );
    // The statically found calls are the graph's edges: mineDiamond's chain of skills.
    let closure = graph.closure("mineDiamond", false);
    for skill in [
        "craftIronPickaxe",
        "smeltRawIron",
        "mineIronOre",
        "craftStonePickaxe",
        "mineCobblestone",
        "craftWoodenPickaxe",
        "craftSticks",
        "craftWoodenPlanks",
        "mineWoodLog",
        "mineBlock",
        "craftItem",
        "smeltItem",
        "exploreUntil",
    ] {
        assert!(closure.contains(skill), "{skill} not in {closure:?}");
    }
}

#[test]
fn a_voyager_trial_is_found_from_above_and_its_newest_version_wins() {
    let loaded = load(&["control_primitives", "voyager-trial"]);
    let trial = &loaded.sources[1];
    assert_eq!(trial.layout.kind, LayoutKind::VoyagerRoot);
    assert!(
        trial.layout.root.ends_with("voyager-trial/skill"),
        "{:?}",
        trial.layout.root
    );
    assert!(trial.layout.skills_json.is_some() && trial.layout.description_dir.is_some());
    // Four files, three skills: craftCraftingTableV2.js replaces craftCraftingTable.js.
    assert_eq!((trial.skills, trial.described), (3, 3));
    let table = loaded.graph.skill("craftCraftingTable").unwrap();
    assert!(
        table.file.ends_with("code/craftCraftingTableV2.js"),
        "{:?}",
        table.file
    );
    // The stub's comment lines are the description.
    assert_eq!(
        table.meta.description,
        "The function is about crafting a crafting table. It mines three logs first, turns one into planks and crafts the table from four planks."
    );
}

#[test]
fn a_folder_without_skills_says_where_it_looked() {
    let empty = tempfile::tempdir().unwrap();
    std::fs::create_dir(empty.path().join("vectordb")).unwrap();
    let err = graph::load(&[empty.path().to_path_buf()], &|_| None)
        .err()
        .expect("no skills");
    let message = err.to_string();
    assert!(
        message.contains("no skills found")
            && message.contains("primitive/, compositional/, code/"),
        "{message}"
    );
}

#[test]
fn a_broken_file_is_left_out_and_what_depends_on_it_in_strict_format_follows() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, source: &str| {
        std::fs::write(dir.path().join(format!("{name}.js")), source).unwrap()
    };
    write("broken", "async function broken(bot) {\n  return (;\n}\n");
    write(
        "strict",
        "skill({ description: \"calls broken\" });\nasync function strict(bot) {\n  return await broken(bot);\n}\n",
    );
    write(
        "loose",
        "async function loose(bot) {\n  return await broken(bot);\n}\n",
    );
    write("fine", "async function fine(bot) { return 1; }\n");
    let loaded = graph::load(&[dir.path().to_path_buf()], &|_| None).unwrap();
    let errors: Vec<String> = loaded
        .problems
        .iter()
        .filter(|p| p.is_error())
        .map(ToString::to_string)
        .collect();
    assert_eq!(errors.len(), 2, "{errors:#?}");
    assert!(
        errors[0].contains("broken.js:2: error: column"),
        "{errors:#?}"
    );
    assert!(
        errors[1].contains("strict.js:3: error: strict calls broken, which is neither a skill"),
        "{errors:#?}"
    );
    let names: Vec<&str> = loaded.graph.library.names().collect();
    assert_eq!(names, ["fine", "loose"]);
    assert_eq!(loaded.sources[0].left_out, 2);

    // With a last good version of the broken file, it stays, and so does what calls it.
    let good = "async function broken(bot) { return 2; }\n".to_string();
    let broken_path = std::fs::canonicalize(dir.path()).unwrap().join("broken.js");
    let loaded = graph::load(&[dir.path().to_path_buf()], &|path| {
        (path == broken_path).then(|| good.clone())
    })
    .unwrap();
    assert_eq!(
        loaded.graph.library.names().collect::<Vec<_>>(),
        ["broken", "fine", "loose", "strict"]
    );
    assert_eq!(loaded.kept_previous, [broken_path]);
}
