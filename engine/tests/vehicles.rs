//! Riding: steering a vehicle and getting off.

mod support;

use support::{LIMIT, block_on, start};

#[test]
fn vehicles_are_steered_and_left() {
    let skill = "async function ride(bot) { await bot.moveVehicle(0, 1); await bot.moveVehicle(-1, 0); await bot.dismount(); }";
    let (bot, engine, _dir) = start(&[("ride", skill)]);
    let outcome = block_on(engine.run("ride", vec![], LIMIT)).unwrap();
    assert!(outcome.success, "{:?}", outcome.error);
    assert_eq!(
        bot.vehicle_inputs(),
        ["steer 0 1", "steer -1 0", "dismount"]
    );
}
