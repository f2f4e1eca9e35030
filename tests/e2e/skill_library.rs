//! The skill library on the generated world: the chain to a diamond skill by skill, each from
//! an empty inventory, and skills of every other category, each checked on the inventory after.

use std::path::Path;

use crate::support::{count_of, exec_report, odyssey, skill_folder};

/// The world these tests play on; mineDiamond's test uses it too.
const SEED: &str = "5";

/// Runs `skill` with `odyssey exec` on a fresh generated world and returns its report; a
/// failed run fails the test with the report. `extra` is a folder of wrapper skills.
fn run(skill: &str, extra: Option<&Path>) -> serde_json::Value {
    run_on(SEED, skill, extra)
}

fn run_on(seed: &str, skill: &str, extra: Option<&Path>) -> serde_json::Value {
    let mut args = vec![
        "exec",
        skill,
        "--world",
        "generated",
        "--seed",
        seed,
        "--timeout",
        "600",
        "--username",
        "librarian",
    ];
    let extra_dir;
    if let Some(dir) = extra {
        extra_dir = dir.display().to_string();
        args.extend(["--skills", graph::builtin::DIR, "--skills", &extra_dir]);
    }
    let output = odyssey(&args);
    let report = exec_report(&output);
    assert!(output.status.success(), "{skill} failed: {report:#}");
    report
}

/// Runs `skill` from an empty inventory and checks that it left at least `at_least` of `item`.
fn from_empty(skill: &str, item: &str, at_least: u64) -> serde_json::Value {
    let report = run(skill, None);
    assert_eq!(
        count_of(&report["inventory_before"], "*"),
        0,
        "{skill} starts with nothing"
    );
    let have = count_of(&report["inventory_after"], item);
    assert!(
        have >= at_least,
        "{skill} left {have} {item}, wanted {at_least}: {report:#}"
    );
    report
}

/// Runs `body` (JavaScript, `bot` in scope) as a wrapper skill, e.g. to be given items first.
fn wrapped(name: &str, body: &str) -> serde_json::Value {
    wrapped_on(SEED, name, body)
}

fn wrapped_on(seed: &str, name: &str, body: &str) -> serde_json::Value {
    let dir = skill_folder(&[(
        name,
        &format!("async function {name}(bot) {{\n{body}\n}}\n"),
    )]);
    run_on(seed, name, Some(dir.path()))
}

/// A wrapper body that gives the bot items with `/give`, then runs `skill`.
fn given(items: &[(&str, u32)], skill: &str) -> String {
    let gives: String = items
        .iter()
        .map(|(item, count)| format!("  bot.chat(\"/give @s {item} {count}\");\n"))
        .collect();
    format!("{gives}  await bot.waitForTicks(10);\n  return await {skill}(bot);")
}

fn chat(report: &serde_json::Value) -> Vec<String> {
    report["chat"]
        .as_array()
        .unwrap()
        .iter()
        .map(|line| line.as_str().unwrap().to_string())
        .collect()
}

// The chain to a diamond, one skill at a time; mineDiamond itself is in skill_graph.rs.

#[test]
fn mine_wood_log_from_empty() {
    from_empty("mineWoodLog", "*_log", 1);
}

#[test]
fn craft_wooden_planks_from_empty() {
    from_empty("craftWoodenPlanks", "*_planks", 4);
}

#[test]
fn craft_sticks_from_empty() {
    from_empty("craftSticks", "stick", 4);
}

#[test]
fn craft_crafting_table_from_empty() {
    from_empty("craftCraftingTable", "crafting_table", 1);
}

#[test]
fn craft_wooden_pickaxe_from_empty() {
    from_empty("craftWoodenPickaxe", "wooden_pickaxe", 1);
}

/// Called from a skill (not through the resolver), the pickaxe gathers its own requirements:
/// three logs make the twelve planks it needs in all (three for it, two for its sticks, four
/// for its table), though its sticks and table use up planks gathered for the pickaxe.
#[test]
fn a_wooden_pickaxe_called_from_a_skill_makes_do_with_three_logs() {
    let report = wrapped(
        "pickaxeFromThreeLogs",
        &given(&[("oak_log", 3)], "craftWoodenPickaxe"),
    );
    assert_eq!(
        count_of(&report["inventory_after"], "wooden_pickaxe"),
        1,
        "{report:#}"
    );
    assert_eq!(report["result"], true, "{report:#}");
}

#[test]
fn mine_cobblestone_from_empty() {
    from_empty("mineCobblestone", "cobblestone", 1);
}

#[test]
fn craft_stone_pickaxe_from_empty() {
    from_empty("craftStonePickaxe", "stone_pickaxe", 1);
}

#[test]
fn craft_furnace_from_empty() {
    from_empty("craftFurnace", "furnace", 1);
}

#[test]
fn mine_iron_ore_from_empty() {
    from_empty("mineIronOre", "raw_iron", 1);
}

#[test]
fn smelt_all_raw_iron_from_empty() {
    from_empty("smeltAllRawIron", "iron_ingot", 1);
}

#[test]
fn craft_iron_pickaxe_from_empty() {
    from_empty("craftIronPickaxe", "iron_pickaxe", 1);
}

// One skill (or more) of every other category. Where a skill's own prerequisites would take
// minutes (a furnace and coal), the bot is given them first; the rest start from nothing.

#[test]
fn collect_wheat_seeds_from_empty() {
    from_empty("collectWheatSeeds", "wheat_seeds", 1);
}

#[test]
fn collect_milk_with_a_bucket() {
    let report = wrapped("milkCow", &given(&[("bucket", 1)], "collectMilkWithBucket"));
    assert_eq!(
        count_of(&report["inventory_after"], "milk_bucket"),
        1,
        "{report:#}"
    );
}

/// On the world of seed 1 the nearest source lies behind sugar cane, which stops the bucket's
/// look from where the pathfinder first gets within reach: the bot must step onto the shore
/// beside the source.
#[test]
fn collect_water_with_a_bucket() {
    let report = wrapped_on(
        "1",
        "fetchWater",
        &given(&[("bucket", 1)], "collectWaterWithBucket"),
    );
    assert_eq!(
        count_of(&report["inventory_after"], "water_bucket"),
        1,
        "{report:#}"
    );
}

#[test]
fn kill_one_cow_from_empty() {
    from_empty("killOneCow", "beef", 1);
}

#[test]
fn equip_sword_or_craft_one_from_empty() {
    let report = from_empty("equipSwordOrCraftOne", "wooden_sword", 1);
    assert_eq!(report["result"], true, "{report:#}");
}

#[test]
fn smelt_sand_into_glass_with_a_furnace_and_coal() {
    let report = wrapped(
        "makeGlass",
        &given(&[("furnace", 1), ("coal", 1)], "smeltSandIntoGlass"),
    );
    assert!(
        count_of(&report["inventory_after"], "glass") >= 1,
        "{report:#}"
    );
}

#[test]
fn cook_beef_with_a_furnace_and_coal() {
    let report = wrapped(
        "makeSteak",
        &given(&[("furnace", 1), ("coal", 1)], "cookBeef"),
    );
    assert!(
        count_of(&report["inventory_after"], "cooked_beef") >= 1,
        "{report:#}"
    );
}

#[test]
fn place_chest_from_empty() {
    let report = from_empty("placeChest", "crafting_table", 1);
    assert!(
        chat(&report).iter().any(|line| line == "I placed chest"),
        "{report:#}"
    );
}

#[test]
fn breed_cow_with_wheat() {
    let report = wrapped("twoCows", &given(&[("wheat", 2)], "breedCow"));
    assert_eq!(report["result"], true, "a calf appeared: {report:#}");
    assert_eq!(
        count_of(&report["inventory_after"], "wheat"),
        0,
        "{report:#}"
    );
}

#[test]
fn plant_wheat_seeds_from_empty() {
    let report = from_empty("plantWheatSeeds", "*_hoe", 1);
    assert_eq!(report["result"], true, "{report:#}");
    assert!(
        chat(&report)
            .iter()
            .any(|line| line == "I planted wheat_seeds"),
        "{report:#}"
    );
}

#[test]
fn make_sugar_from_empty() {
    from_empty("makeSugar", "sugar", 1);
}

#[test]
fn hoe_farmland_from_empty() {
    let report = from_empty("hoeFarmland", "wooden_hoe", 1);
    assert_eq!(report["result"], true, "{report:#}");
}

#[test]
fn shear_one_sheep_with_shears() {
    let report = wrapped("shearSheep", &given(&[("shears", 1)], "shearOneSheep"));
    assert!(
        count_of(&report["inventory_after"], "white_wool") >= 1,
        "{report:#}"
    );
}

#[test]
fn catch_fish_with_a_rod() {
    let report = wrapped("goFishing", &given(&[("fishing_rod", 1)], "catchFish"));
    assert!(
        count_of(&report["inventory_after"], "cod")
            + count_of(&report["inventory_after"], "salmon")
            >= 1,
        "{report:#}"
    );
}
