//! What the agent observes, read from a real bot on the test server: status, inventory,
//! nearby blocks, creatures, and a chest's contents once the bot has looked inside.

use std::sync::Arc;
use std::time::Duration;

use agent::play::observation::{ChestContents, Observer};
use agent::session::bundled_server::BundledServer;

use crate::support::{connect, runtime, skill_folder, wait_until};

#[test]
fn an_observation_shows_the_chest_the_bot_filled_and_the_cow_beside_it() {
    let server = BundledServer::start().unwrap();
    let runtime = runtime();
    let bot = Arc::new(connect(&runtime, &server.address(), "watcher"));
    let skills = skill_folder(&[("useChest", crate::containers::USE_CHEST)]);
    let engine = engine::Engine::start(
        bot.clone(),
        engine::SkillLibrary::load_dir(skills.path()).unwrap(),
    )
    .unwrap();
    let observer = Observer::default();
    runtime.block_on(async { observer.attach(&bot) });
    let outcome = runtime
        .block_on(engine.run("useChest", vec![], Duration::from_secs(60)))
        .unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    bot.chat("/summon cow ~3 ~ ~3").unwrap();
    wait_until("the cow is seen", Duration::from_secs(10), || {
        bot.entities()
            .unwrap()
            .iter()
            .any(|entity| entity.name == "cow")
    });

    let observation = observer.observe(&bot).unwrap();
    assert_eq!(observation.inventory.get("cobblestone"), Some(&12));
    assert_eq!(observation.status.health, 20.0);
    assert_eq!(observation.status.name, "watcher");
    assert!(
        observation.voxels.contains("chest") && observation.voxels.contains("grass_block"),
        "{:?}",
        observation.voxels
    );
    assert!(
        observation.status.entities["cow"] < 6.0,
        "{:?}",
        observation.status.entities
    );
    let chests: Vec<&ChestContents> = observation.nearby_chests.values().collect();
    assert_eq!(
        chests,
        [&ChestContents::Known(
            [("cobblestone".to_string(), 8)].into()
        )]
    );
    let text = observation.describe();
    assert!(
        text.contains("cobblestone x8")
            && text.contains("cow (")
            // One slot or two: where the server puts the four taken back varies with timing.
            && (text.contains("Inventory (1/36 slots used): cobblestone x12")
                || text.contains("Inventory (2/36 slots used): cobblestone x12")),
        "{text}"
    );
    let json = serde_json::to_value(&observation).unwrap();
    assert_eq!(json["status"]["equipment"].as_array().unwrap().len(), 6);
    assert!(json["status"]["timeOfDay"].is_string() && json["nearbyChests"].is_object());
}

#[test]
fn recipes_and_advancements_unlock_from_what_the_bot_carries() {
    let server = BundledServer::start().unwrap();
    let runtime = runtime();
    let bot = connect(&runtime, &server.address(), "learner");
    assert_eq!(
        (bot.recipes_unlocked(), bot.advancements_made().len()),
        (0, 0),
        "a new player has unlocked nothing"
    );
    bot.chat("/give @s oak_log 1").unwrap();
    wait_until(
        "oak_log's recipes are unlocked",
        Duration::from_secs(10),
        || bot.recipes_unlocked() > 0,
    );
    let from_logs = bot.recipes_unlocked();
    assert!(bot.advancements_made().is_empty());
    bot.chat("/give @s crafting_table 1").unwrap();
    bot.chat("/give @s cobblestone 3").unwrap();
    wait_until("two advancements are made", Duration::from_secs(10), || {
        bot.advancements_made().len() == 2
    });
    assert_eq!(
        bot.advancements_made(),
        ["minecraft:story/mine_stone", "minecraft:story/root"]
    );
    assert!(
        bot.recipes_unlocked() > from_logs,
        "cobblestone and the table unlock more recipes"
    );
}
