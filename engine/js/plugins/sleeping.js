// Beds: `sleep` lies down in one (at night, as vanilla allows), `wake` gets up, `isSleeping`.

// Vanilla lets players into bed from this time of day to that one (without a thunderstorm).
const NIGHT_STARTS = 12542;
const NIGHT_ENDS = 23459;
const SLEEP_WAIT_TICKS = 40;

export function inject(bot, ops) {
  Object.defineProperty(bot, "isSleeping", { get: () => ops.op_odyssey_is_sleeping(), enumerable: true });

  /** Lies down in `bed` (a bed block) and resolves once in it; at night only, as vanilla. */
  bot.sleep = async (bed) => {
    if (!bed?.name?.endsWith("_bed")) throw new TypeError("bot.sleep expects a bed block, e.g. bot.findBlock({ matching: ... })");
    if (bot.isSleeping) throw new Error("already sleeping");
    const time = bot.time.timeOfDay;
    if (time < NIGHT_STARTS || time > NIGHT_ENDS) throw new Error("it's not night: beds can be used from 12542 to 23459");
    await bot.activateBlock(bed);
    for (let tick = 0; tick < SLEEP_WAIT_TICKS; tick++) {
      if (bot.isSleeping) return;
      await bot.waitForTicks(1);
    }
    throw new Error("the server did not let the bot sleep (too far, monsters near, or the bed is taken)");
  };
  bot.wake = async () => {
    if (!bot.isSleeping) throw new Error("already awake");
    await ops.op_odyssey_wake();
  };
}
