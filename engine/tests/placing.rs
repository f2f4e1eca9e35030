//! Placing blocks: the block leaves the hand.

use protocol::BlockPos;

mod support;

use support::{LIMIT, block_on, start};

#[test]
fn placing_a_block_takes_it_from_the_hand() {
    let skill = r#"
async function build(bot) {
  await bot.placeBlock(bot.blockAt(new Vec3(0, 4, 0)), new Vec3(0, 1, 0));
  let bad;
  try { await bot.placeBlock(bot.blockAt(new Vec3(0, 4, 0)), new Vec3(1, 1, 0)); } catch (err) { bad = err.message; }
  return [bot.blockAt(new Vec3(0, 5, 0)).name, bot.inventory.count("dirt"), bad];
}"#;
    let (bot, engine, _dir) = start(&[("build", skill)]);
    bot.set_block(BlockPos::new(0, 4, 0), "grass_block");
    bot.give(36, "dirt", 3);
    let outcome = block_on(engine.run("build", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result[0], "dirt");
    assert_eq!(outcome.result[1], 2);
    assert!(outcome.result[2].as_str().unwrap().contains("unit vector"));
}
