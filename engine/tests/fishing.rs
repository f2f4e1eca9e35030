//! Fishing: waiting for the bite and reeling the catch in.

use serde_json::json;

mod support;

use support::{LIMIT, block_on, mob, start};

#[test]
fn fishing_waits_for_the_bite_and_reels_the_catch_in() {
    use protocol::EntityInfo;
    let skill = r#"skill({ description: "odyssey format: the plain bot, without Voyager's wrappers" });
async function fishOnce(bot) {
  await bot.equip("fishing_rod", "hand");
  await bot.fish();
  return bot.inventory.count("cod");
}"#;
    let (bot, engine, _dir) = start(&[("fishOnce", skill)]);
    bot.give(36, "fishing_rod", 1);
    bot.add_entity(EntityInfo {
        health: None,
        biting: Some(true),
        ..mob(7, "fishing_bobber", 3.0)
    });
    let outcome = block_on(engine.run("fishOnce", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!(1));

    let without_rod = "skill({});\nasync function noRod(bot) { await bot.fish(); }";
    let (_bot, engine, _dir) = start(&[("noRod", without_rod)]);
    let outcome = block_on(engine.run("noRod", vec![], LIMIT)).unwrap();
    assert!(
        outcome
            .error
            .unwrap()
            .message
            .contains("holds no fishing_rod")
    );
}
