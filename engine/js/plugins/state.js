// The bot itself: `bot.entity`, health and food, game mode, where it looks. Read live.
const TAU = 2 * Math.PI;
const mod = (value, base) => ((value % base) + base) % base;
const toRadians = (degrees) => (degrees * Math.PI) / 180;
const toDegrees = (radians) => (radians * 180) / Math.PI;

// Mineflayer's angles: radians, yaw 0 facing north (-z) and growing counter-clockwise.
const fromNotchianYaw = (yaw) => mod(Math.PI - toRadians(yaw), TAU);
const fromNotchianPitch = (pitch) => mod(toRadians(-pitch) + Math.PI, TAU) - Math.PI;
const toNotchianYaw = (yaw) => toDegrees(Math.PI - yaw);
const toNotchianPitch = (pitch) => toDegrees(-pitch);

export function inject(bot, ops, { Vec3 }) {
  const state = () => ops.op_odyssey_state();
  bot.entity = {
    type: "player",
    name: "player",
    height: 1.8,
    width: 0.6,
    get id() {
      return state().entityId;
    },
    get username() {
      return state().username;
    },
    get position() {
      return new Vec3(ops.op_odyssey_position());
    },
    get velocity() {
      return new Vec3(state().velocity);
    },
    get yaw() {
      return fromNotchianYaw(state().yaw);
    },
    get pitch() {
      return fromNotchianPitch(state().pitch);
    },
    get onGround() {
      return state().onGround;
    },
  };
  Object.defineProperties(bot, {
    username: { get: () => state().username, enumerable: true },
    health: { get: () => state().health, enumerable: true },
    food: { get: () => state().food, enumerable: true },
    foodSaturation: { get: () => state().foodSaturation, enumerable: true },
    // Mineflayer counts oxygen 0-20; the server counts air in ticks, 0-300.
    oxygenLevel: { get: () => Math.round(state().oxygen / 15), enumerable: true },
    quickBarSlot: { get: () => state().quickBarSlot, enumerable: true },
  });
  bot.game = {
    get gameMode() {
      return state().gameMode;
    },
    dimension: "overworld",
    // The 26.1 overworld's, the one dimension odyssey's bot plays in (Mineflayer reads them
    // from the dimension type; the test server's worlds use the same 384-block columns).
    minY: -64,
    height: 384,
  };
  bot.version = "26.1";
  bot.majorVersion = "26.1";

  bot.lookAt = async (point) => {
    await ops.op_odyssey_look_at(new Vec3(point));
  };
  bot.look = async (yaw, pitch) => {
    await ops.op_odyssey_look(toNotchianYaw(yaw), toNotchianPitch(pitch));
  };
}
