// What Voyager's and Odyssey's Node harness gives the code it evaluates (its index.js and
// lib/skillLoader.js), for skill libraries written against it:
// - every skill: the fail counters the control primitives count up to their limit, reset at
//   the start of each run as the harness resets them each step; `bot.save(event)`; and
//   `bot.inventoryUsed()`;
// - skills in Voyager's format (no `skill({ ... })`): a bot whose `sleep`, `fish`, `consume`,
//   `useOn`, `activateBlock` and `chat` behave as skillLoader's wrappers make them (waits
//   around sleeping, eating and using, a rod and a time limit for fishing, a reach limit for
//   using), and whose `pvp.attack` resolves as soon as the attack starts, as mineflayer-pvp's
//   does (odyssey's own skills await the whole fight).

export const FAIL_COUNTERS = [
  "_craftItemFailCount", "_killMobFailCount", "_mineBlockFailCount", "_placeItemFailCount", "_smeltItemFailCount",
];

/** Sets every fail counter of `scope` (the skills' global scope) back to zero. */
export function resetFailCounters(scope) {
  for (const name of FAIL_COUNTERS) scope[name] = 0;
}

/** The slots skillLoader counts as used: the 36 of the main inventory and hotbar, 9 to 44. */
const MAIN_SLOTS = [9, 45];
/** How far skillLoader lets the bot use an entity or block, in blocks. */
const USE_REACH = 6;
/** How long skillLoader lets one cast wait for a bite. */
const FISH_LIMIT_MS = 60_000;

export function inject(bot) {
  // Voyager turns this event into an `onSave` observation; here it is an ordinary event
  // skills and the host can listen to.
  bot.save = (eventName) => {
    bot.emit("save", String(eventName));
  };
  bot.inventoryUsed = () => bot.inventory.slots.slice(...MAIN_SLOTS).filter((slot) => slot !== null).length;
}

/** `bot` as Voyager-format skills see it: the same bot, with skillLoader's wrapped methods. */
export function voyagerBot(bot) {
  const wrapped = Object.create(bot);
  const tooFar = (what, position) => {
    const distance = bot.entity.position.distanceTo(position);
    if (distance <= USE_REACH) return false;
    bot.chat(`${what} is ${distance.toFixed(1)} blocks away, too far to use (${USE_REACH} at most)`);
    return true;
  };
  Object.assign(wrapped, {
    async sleep(bed) {
      await bot.waitForTicks(20);
      await bot.sleep(bed);
      await bot.waitForTicks(135);
    },
    async fish() {
      if (bot.heldItem?.name !== "fishing_rod") {
        bot.chat("I need to hold a fishing rod to fish");
        return;
      }
      let timer;
      const limit = new Promise((_, reject) => {
        timer = setTimeout(() => reject(new Error(`fishing: no bite within ${FISH_LIMIT_MS / 1000} s`)), FISH_LIMIT_MS);
      });
      try {
        await Promise.race([bot.fish(), limit]);
      } catch (err) {
        // Reel the line in, as skillLoader does when the time is up.
        if (bot.heldItem?.name === "fishing_rod") await bot.activateItem().catch(() => {});
        throw err;
      } finally {
        clearTimeout(timer);
      }
    },
    async consume() {
      await bot.consume();
      await bot.waitForTicks(20);
    },
    async useOn(entity) {
      if (entity?.position && tooFar(entity.name ?? "the entity", entity.position)) return;
      await bot.useOn(entity);
      await bot.waitForTicks(20);
    },
    async activateBlock(block, ...rest) {
      if (block?.position && tooFar(block.name ?? "the block", block.position)) return;
      await bot.activateBlock(block, ...rest);
    },
    chat(message) {
      bot.chat(message);
      bot.emit("chatEvent", "bot", String(message));
    },
    // mineflayer-pvp's attack resolves once the attack has started; Voyager's killMob then
    // waits for `entityGone` or `stoppedAttacking` itself.
    pvp: Object.create(bot.pvp, {
      attack: {
        value: async (entity) => {
          if (!entity || typeof entity.id !== "number") throw new TypeError("bot.pvp.attack expects an entity");
          bot.pvp.attack(entity).catch(() => {});
        },
      },
    }),
  });
  return wrapped;
}
