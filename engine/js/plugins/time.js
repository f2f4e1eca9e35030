// The world's clock: `bot.time` (read live from the server's time updates) and
// `waitForTicks`.

export function inject(bot, ops) {
  bot.waitForTicks = (ticks) => ops.op_odyssey_wait_ticks(ticks);

  bot.time = {
    get timeOfDay() {
      return ops.op_odyssey_time()?.timeOfDay ?? 0;
    },
    get age() {
      return ops.op_odyssey_time()?.age ?? 0;
    },
    get day() {
      return Math.floor(this.age / 24000);
    },
    get isDay() {
      return this.timeOfDay < 13000 || this.timeOfDay >= 23000;
    },
  };
}
