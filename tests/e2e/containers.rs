//! Chests on the test server: what goes in stays in, and comes back out.

use std::time::Duration;

use serde_json::json;

use crate::support::run_skill;

pub const USE_CHEST: &str = r#"
async function useChest(bot) {
  bot.chat(`/give ${bot.username} chest 1`);
  bot.chat(`/give ${bot.username} cobblestone 20`);
  for (let tick = 0; tick < 60 && (bot.inventory.count("chest") < 1 || bot.inventory.count("cobblestone") < 20); tick++) {
    await bot.waitForTicks(1);
  }
  await bot.equip("chest", "hand");
  const feet = bot.entity.position.floored();
  await bot.placeBlock(bot.blockAt(feet.offset(2, -1, 0)), new Vec3(0, 1, 0));
  const block = bot.findBlock({ matching: "chest", maxDistance: 6 });
  let chest = await bot.openContainer(block);
  await chest.deposit("cobblestone", null, 12);
  await chest.withdraw("cobblestone", null, 4);
  chest.close();
  chest = await bot.openContainer(block);
  const inside = chest.containerItems().map((item) => [item.name, item.count]);
  chest.close();
  return { inside, carried: bot.inventory.count("cobblestone") };
}"#;

#[test]
fn a_chest_keeps_what_is_deposited_and_gives_it_back() {
    let result = run_skill("keeper", "useChest", USE_CHEST, Duration::from_secs(60));
    assert_eq!(
        result,
        json!({ "inside": [["cobblestone", 8]], "carried": 12 })
    );
}
