//! Using items: eating, using blocks, items on entities.

use engine::{Engine, SkillLibrary};
use protocol::BlockPos;
use serde_json::json;

mod support;

use support::{LIMIT, block_on, mob, start};

#[test]
fn eating_needs_food_and_hunger_and_blocks_can_be_used() {
    let skill = r#"
async function snack(bot) {
  const errors = [];
  try { await bot.consume(); } catch (err) { errors.push(err.message); }
  await bot.equip("bread", "hand");
  try { await bot.consume(); } catch (err) { errors.push(err.message); }
  bot.chat("/food 10");
  await bot.waitForTicks(1);
  await bot.equip("dirt", "hand");
  try { await bot.consume(); } catch (err) { errors.push(err.message); }
  await bot.activateBlock(bot.blockAt(new Vec3(2, 4, 0)));
  return errors;
}"#;
    let (bot, engine, dir) = start(&[("snack", skill)]);
    bot.give(20, "bread", 2);
    bot.give(21, "dirt", 1);
    bot.set_block(BlockPos::new(2, 4, 0), "crafting_table");
    let outcome = block_on(engine.run("snack", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.result,
        json!([
            "cannot eat: the bot holds nothing",
            "cannot eat bread: the bot is not hungry",
            "cannot eat dirt: it is not food"
        ])
    );
    assert_eq!(bot.activated(), vec![BlockPos::new(2, 4, 0)]);

    bot.set_food(10);
    let eat = "async function eat(bot) { await bot.equip('bread', 'hand'); await bot.consume(); return [bot.food, bot.inventory.count('bread')]; }";
    std::fs::write(dir.path().join("eat.js"), eat).unwrap();
    let engine = Engine::start(bot.clone(), SkillLibrary::load_dir(dir.path()).unwrap()).unwrap();
    let outcome = block_on(engine.run("eat", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([20, 1]));
}

#[test]
fn items_are_used_on_entities_and_released() {
    use protocol::EntityInfo;
    let skill = r#"
async function useAll(bot) {
  const cow = bot.nearestEntity((e) => e.name === "cow");
  await bot.equip("bucket", "hand");
  await bot.useOn(cow);
  await bot.activateEntity(cow);
  await bot.activateItem();
  await bot.deactivateItem();
  await bot.activateItem(true);
  let missing;
  try { await bot.activateEntity({ id: 99 }); } catch (err) { missing = err.message; }
  return missing;
}"#;
    let (bot, engine, _dir) = start(&[("useAll", skill)]);
    bot.give(36, "bucket", 1);
    bot.give(45, "shield", 1);
    bot.add_entity(EntityInfo {
        health: Some(10.0),
        ..mob(5, "cow", 1.0)
    });
    let outcome = block_on(engine.run("useAll", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert!(
        outcome.result.as_str().unwrap().contains("99"),
        "{}",
        outcome.result
    );
    assert_eq!(
        bot.uses(),
        [
            "interact 5",
            "interact 5",
            "use main bucket",
            "release",
            "use off shield"
        ]
    );
}
