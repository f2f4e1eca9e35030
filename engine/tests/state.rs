//! The bot itself: its position, health and food, and its angles in Mineflayer's units.
use serde_json::json;

mod support;

use support::{LIMIT, block_on, start};

#[test]
fn self_state_and_angles_use_mineflayer_units() {
    let skill = r#"
async function status(bot) {
  await bot.look(Math.PI / 2, 0.5);
  return [bot.health, bot.food, bot.oxygenLevel, bot.game.gameMode, bot.username, bot.version,
    Math.round(bot.entity.yaw * 1000) / 1000, Math.round(bot.entity.pitch * 1000) / 1000, bot.entity.onGround];
}"#;
    let (_bot, engine, _dir) = start(&[("status", skill)]);
    let outcome = block_on(engine.run("status", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        outcome.result,
        json!([20, 20, 20, "survival", "fake", "26.1", 1.571, 0.5, true])
    );
}
