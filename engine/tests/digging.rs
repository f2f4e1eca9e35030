//! Digging: collectBlock digs each target and counts them.

use protocol::BlockPos;
use serde_json::json;

mod support;

use support::{LIMIT, block_on, start};

#[test]
fn collect_block_digs_each_target_and_counts_them() {
    let skill = r#"
async function collect(bot) {
  const targets = bot.findBlocks({ matching: "oak_log", maxDistance: 16, count: 5 }).map((p) => bot.blockAt(p));
  const dug = await bot.collectBlock.collect(targets);
  return [targets.length, dug, bot.inventory.count("oak_log")];
}"#;
    let (bot, engine, _dir) = start(&[("collect", skill)]);
    bot.set_block(BlockPos::new(2, 4, 0), "oak_log");
    bot.set_block(BlockPos::new(2, 5, 0), "oak_log");
    let outcome = block_on(engine.run("collect", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(outcome.result, json!([2, 2, 2]));
}
