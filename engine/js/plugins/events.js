// Mineflayer's events: bot.on / once / off / removeListener / removeAllListeners / emit.
// Server events are pumped from Rust only while someone listens for one; physicsTick fires
// each game tick while it has listeners. Listeners belong to the skill run that added them.
const SERVER_EVENTS = ["chat", "whisper", "message", "messagestr", "spawn", "death", "health", "entitySpawn",
  "entityGone", "entityDead", "itemDrop", "playerCollect", "end"];
const TICK_EVENTS = ["physicsTick", "physicTick"];

let listeners = new Map();

/** Called as each skill run starts. */
export function beginRun() {
  listeners = new Map();
}

export function inject(bot, ops, shared) {
  let pumping = false;
  let ticking = false;
  const countOf = (names) => names.reduce((total, name) => total + (listeners.get(name)?.length ?? 0), 0);

  const add = (name, listener, once) => {
    if (typeof listener !== "function") throw new TypeError(`bot.on("${name}") needs a function`);
    if (!listeners.has(name)) listeners.set(name, []);
    listeners.get(name).push({ listener, once });
    if (SERVER_EVENTS.includes(name) && !pumping) pump();
    if (TICK_EVENTS.includes(name) && !ticking) tick();
    return bot;
  };
  const remove = (name, listener) => {
    const list = listeners.get(name) ?? [];
    const index = list.findIndex((entry) => entry.listener === listener);
    if (index !== -1) list.splice(index, 1);
    return bot;
  };

  bot.on = bot.addListener = (name, listener) => add(name, listener, false);
  bot.once = (name, listener) => add(name, listener, true);
  bot.off = bot.removeListener = remove;
  bot.removeAllListeners = (name) => {
    if (name === undefined) listeners = new Map();
    else listeners.delete(name);
    return bot;
  };
  bot.listenerCount = (name) => listeners.get(name)?.length ?? 0;
  bot.emit = (name, ...args) => {
    const list = listeners.get(name);
    if (!list || list.length === 0) return false;
    for (const entry of [...list]) {
      if (entry.once) remove(name, entry.listener);
      try {
        entry.listener(...args);
      } catch (err) {
        // As in Node, a throwing listener is an uncaught error: it fails the skill run.
        queueMicrotask(() => {
          throw err;
        });
      }
    }
    return true;
  };

  const entityOf = (id, fallback) => (id === bot.entity.id ? bot.entity : bot.entities[id] ?? fallback);
  const dispatch = (event) => {
    switch (event.event) {
      case "chat": {
        // Mineflayer's position names: a whisper is "whisper" (and no "chat") for listeners.
        const position = event.whisper ? "whisper" : "chat";
        bot.emit("messagestr", event.message, position);
        bot.emit("message", { text: event.message, toString: () => event.message }, position);
        if (event.username) bot.emit(position, event.username, event.message);
        break;
      }
      case "entitySpawn": {
        const entity = entityOf(event.id, { id: event.id, name: event.name, position: event.position });
        bot.emit("entitySpawn", entity);
        if (event.name === "item") bot.emit("itemDrop", entity);
        break;
      }
      case "entityGone":
        bot.emit("entityGone", shared.knownEntity?.(event.id) ?? { id: event.id, name: event.name });
        shared.forgetEntity?.(event.id);
        break;
      case "entityDead":
        bot.emit("entityDead", entityOf(event.id, { id: event.id }));
        break;
      case "playerCollect":
        bot.emit("playerCollect", entityOf(event.collector, { id: event.collector }), { id: event.collected, count: event.count });
        break;
      case "end":
        bot.emit("end", event.reason);
        break;
      default:
        bot.emit(event.event); // spawn, death, health
    }
  };

  async function pump() {
    pumping = true;
    try {
      while (countOf(SERVER_EVENTS) > 0) {
        for (const event of await ops.op_odyssey_next_events()) dispatch(event);
      }
    } catch {
      // The run ended (its pending calls are cancelled) or the connection did.
    } finally {
      pumping = false;
    }
  }

  async function tick() {
    ticking = true;
    try {
      while (countOf(TICK_EVENTS) > 0) {
        await bot.waitForTicks(1);
        bot.emit("physicsTick");
        bot.emit("physicTick");
      }
    } catch {
      // as above
    } finally {
      ticking = false;
    }
  }
}
