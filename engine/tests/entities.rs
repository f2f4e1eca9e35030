//! Entities: finding and attacking them.
use serde_json::json;

mod support;

use support::{LIMIT, block_on, mob, start};

#[test]
fn entities_are_found_nearest_first_and_can_be_attacked() {
    let skill = r#"
async function hunt(bot) {
  const golem = bot.nearestEntity((e) => e.name === "iron_golem");
  const any = bot.nearestEntity();
  await bot.attack(golem);
  return [golem.id, golem.type, golem.displayName, any.id, Object.keys(bot.entities).length,
    bot.nearestEntity((e) => e.name === "zombie")];
}"#;
    let (bot, engine, _dir) = start(&[("hunt", skill)]);
    bot.add_entity(mob(7, "iron_golem", 9.0));
    bot.add_entity(mob(8, "iron_golem", 4.0));
    bot.add_entity(mob(9, "pig", 2.0));
    let outcome = block_on(engine.run("hunt", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([8, "mob", "Iron Golem", 9, 3, null]));
    assert_eq!(bot.attacked(), vec![8]);
}
