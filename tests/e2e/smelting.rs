//! A furnace on the test server: fuel and raw iron in, iron ingots out.

use std::time::Duration;

use serde_json::json;

use crate::support::run_skill;

const SMELT_IRON: &str = r#"
async function smeltIron(bot) {
  for (const [item, count] of [["furnace", 1], ["raw_iron", 2], ["coal", 1]]) bot.chat(`/give ${bot.username} ${item} ${count}`);
  for (let tick = 0; tick < 60 && bot.inventory.count("coal") < 1; tick++) await bot.waitForTicks(1);
  await bot.equip("furnace", "hand");
  const feet = bot.entity.position.floored();
  await bot.placeBlock(bot.blockAt(feet.offset(2, -1, 0)), new Vec3(0, 1, 0));
  const furnace = await bot.openFurnace(bot.findBlock({ matching: "furnace", maxDistance: 6 }));
  await furnace.putFuel("coal", null, 1);
  await furnace.putInput("raw_iron", null, 2);
  let sawProgress = false;
  let sawFuel = false;
  for (let tick = 0; tick < 600 && (furnace.outputItem()?.count ?? 0) < 2; tick++) {
    await bot.waitForTicks(1);
    sawProgress ||= furnace.progress > 0;
    sawFuel ||= furnace.fuel > 0;
  }
  const output = await furnace.takeOutput();
  furnace.close();
  return { output: [output?.name, output?.count], ingots: bot.inventory.count("iron_ingot"),
    rawLeft: bot.inventory.count("raw_iron"), sawProgress, sawFuel };
}"#;

#[test]
fn raw_iron_smelts_into_ingots_in_a_placed_furnace() {
    let result = run_skill("smelter", "smeltIron", SMELT_IRON, Duration::from_secs(60));
    assert_eq!(
        result,
        json!({ "output": ["iron_ingot", 2], "ingots": 2, "rawLeft": 0, "sawProgress": true, "sawFuel": true })
    );
}
