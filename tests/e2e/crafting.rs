//! Crafting on the test server: the inventory's 2x2 grid, then a placed crafting table.

use std::time::Duration;

use serde_json::json;

use crate::support::run_skill;

const CRAFT_PICKAXE: &str = r#"
async function craftPickaxe(bot) {
  bot.chat(`/give ${bot.username} oak_log 3`);
  for (let tick = 0; tick < 60 && bot.inventory.count("oak_log") < 3; tick++) await bot.waitForTicks(1);
  const craft = async (name, times, table) => {
    const [recipe] = bot.recipesFor(name, null, 1, table);
    if (!recipe) throw new Error(`no recipe for ${name} from this inventory`);
    await bot.craft(recipe, times, table);
  };
  await craft("oak_planks", 3, null);
  await craft("stick", 1, null);
  await craft("crafting_table", 1, null);
  let refused;
  try { await bot.craft(bot.recipesAll("wooden_pickaxe", null, true)[0], 1, null); } catch (err) { refused = err.message; }

  await bot.equip("crafting_table", "hand");
  const feet = bot.entity.position.floored();
  await bot.placeBlock(bot.blockAt(feet.offset(2, -1, 0)), new Vec3(0, 1, 0));
  const table = bot.findBlock({ matching: "crafting_table", maxDistance: 6 });
  await craft("wooden_pickaxe", 1, table);
  const count = (name) => bot.inventory.count(name);
  return {
    logs: count("oak_log"), planks: count("oak_planks"), sticks: count("stick"),
    tables: count("crafting_table"), pickaxes: count("wooden_pickaxe"), refused,
  };
}"#;

#[test]
fn planks_sticks_a_table_and_a_pickaxe_are_crafted_on_the_test_server() {
    let result = run_skill(
        "crafter",
        "craftPickaxe",
        CRAFT_PICKAXE,
        Duration::from_secs(60),
    );
    assert_eq!(
        result,
        json!({
            "logs": 0, "planks": 3, "sticks": 2, "tables": 0, "pickaxes": 1,
            "refused": "I cannot make wooden_pickaxe because I need: a crafting table nearby"
        })
    );
}
