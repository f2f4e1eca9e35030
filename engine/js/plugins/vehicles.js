// Riding: `moveVehicle` steers what the bot sits in, `dismount` gets off; getting in is
// `activateEntity` on the vehicle (entities.js).

export function inject(bot, ops) {
  /** Right-click a vehicle with `activateEntity` to get in; these steer it and get out. */
  bot.moveVehicle = async (left, forward) => {
    await ops.op_odyssey_steer_vehicle(Number(left), Number(forward));
  };
  bot.dismount = async () => {
    await ops.op_odyssey_dismount();
  };
}
