//! The world: finding blocks.

use protocol::BlockPos;
use serde_json::json;

mod support;

use support::{LIMIT, block_on, start};

#[test]
fn find_blocks_takes_a_predicate_over_blocks() {
    let skill = r#"
async function logs(bot) {
  const found = bot.findBlocks({ matching: (block) => block.name.endsWith("_log"), maxDistance: 16, count: 10 });
  const none = bot.findBlocks({ matching: () => false, maxDistance: 16, count: 10 });
  return [found.length, none.length, bot.findBlock({ matching: (b) => b.name === "stone", maxDistance: 16 }).name];
}"#;
    let (bot, engine, _dir) = start(&[("logs", skill)]);
    bot.set_block(BlockPos::new(1, 4, 0), "oak_log");
    bot.set_block(BlockPos::new(2, 4, 0), "birch_log");
    bot.set_block(BlockPos::new(3, 4, 0), "stone");
    let outcome = block_on(engine.run("logs", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([2, 0, "stone"]));
}
