//! Beds: sleeping at night only, and waking.

use protocol::BlockPos;
use serde_json::json;

mod support;

use support::{LIMIT, block_on, start};

#[test]
fn the_bot_sleeps_in_a_bed_at_night_only_and_wakes() {
    let skill = r#"skill({ description: "odyssey format: the plain bot, without Voyager's wrappers" });
async function bedtime(bot) {
  const bed = bot.blockAt(new Vec3(1, 0, 0));
  const tried = await bot.sleep(bed).then(() => "slept", (err) => err.message);
  if (!bot.isSleeping) return [tried];
  await bot.wake();
  return [tried, bot.isSleeping];
}"#;
    let (bot, engine, _dir) = start(&[("bedtime", skill)]);
    bot.set_block(BlockPos::new(1, 0, 0), "red_bed");
    let outcome = block_on(engine.run("bedtime", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    // The in-memory bot's clock stands at 1000: morning.
    assert!(
        outcome.result[0].as_str().unwrap().contains("not night"),
        "{}",
        outcome.result
    );
    bot.set_time_of_day(18_000);
    let outcome = block_on(engine.run("bedtime", vec![], LIMIT)).unwrap();
    assert_eq!(
        outcome.result,
        json!(["slept", false]),
        "asleep, then awake: {:?}",
        outcome.error
    );
}
