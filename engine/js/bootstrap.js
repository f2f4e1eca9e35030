// Sets up the scope skills run in (`bot`, `Vec3`, the pathfinder goals) and closes every
// other door: after this, skill code reaches the host only through the bot's methods.
import * as ops from "ext:core/ops";
// The entry module begins with an import of every plugin and two objects of them,
// `capabilities` and `builtOnThem`, made by the engine from its list of capabilities
// (engine/src/ops/mod.rs); the other modules are imported here. Every module is imported by
// the entry module and only there: on the QuickJS backend, deno_core's module map mishandles
// import edges between extension modules other than the entry point's.
import { Vec3 } from "ext:odyssey/vec3.js";
import * as items from "ext:odyssey/items.js";
import { createBot } from "ext:odyssey/bot.js";
import * as voyager from "ext:odyssey/voyager.js";

const { pathfinder, events } = capabilities;
const { goals, Movements } = pathfinder;
const plugins = [...Object.values(capabilities), ...Object.values(builtOnThem), voyager];
const bot = createBot(ops, plugins, { Vec3, goals, items });
const botForVoyager = voyager.voyagerBot(bot);

Object.assign(globalThis, { bot, Vec3, Movements, goals, ...goals, ...timers(), console: skillConsole() });
// Voyager's skills read `mcData` as a global; it is built on first use.
Object.defineProperty(globalThis, "mcData", { get: () => bot.registry, configurable: true });

// `skill({ ... })` above a skill's function declares its metadata. The engine reads that
// object from the file statically and attaches it as `NAME.meta`; evaluating the call itself
// has nothing left to do.
globalThis.skill = (meta) => meta;

// The web's timers, which Voyager's skills use (QuickJS has none). A timer belongs to the run
// that set it: when the run ends, its pending waits are cancelled and their callbacks never run.
function timers() {
  let nextId = 1;
  const live = new Set();
  const wait = (millis) => ops.op_odyssey_sleep(Math.max(0, Math.floor(Number(millis) || 0)));
  const setTimeout = (callback, millis, ...args) => {
    const id = nextId++;
    live.add(id);
    wait(millis).then(() => live.delete(id) && callback(...args), () => live.delete(id));
    return id;
  };
  const setInterval = (callback, millis, ...args) => {
    const id = nextId++;
    live.add(id);
    const tick = () => wait(millis).then(() => {
      if (!live.has(id)) return;
      callback(...args);
      tick();
    }, () => live.delete(id));
    tick();
    return id;
  };
  const clear = (id) => { live.delete(id); };
  return { setTimeout, setInterval, clearTimeout: clear, clearInterval: clear };
}

// `console.*` goes to the host's log and the run's report, never to stdout (where `exec`
// prints its report): Node prints what it is given as util.inspect would, roughly so here.
function skillConsole() {
  const show = (value) => {
    if (typeof value === "string") return value;
    if (value instanceof Error) return value.stack ?? String(value);
    if (typeof value === "function") return `[Function: ${value.name || "anonymous"}]`;
    if (value === undefined || typeof value !== "object") return String(value);
    try {
      return JSON.stringify(value);
    } catch {
      return String(value);
    }
  };
  // Odyssey's mineBlock logs whole block lists: a line is cut, not the process's log flooded.
  const LINE_LIMIT = 16 * 1024;
  const cut = (line) => (line.length > LINE_LIMIT ? `${line.slice(0, LINE_LIMIT)}... (${line.length} characters)` : line);
  const writer = (level) => (...values) => ops.op_odyssey_log(level, cut(values.map(show).join(" ")));
  return {
    log: writer("log"), info: writer("info"), debug: writer("debug"), trace: writer("debug"),
    warn: writer("warn"), error: writer("error"),
  };
}

// What the bot offers, taken once by the engine for `odyssey check`: each member, and the
// members of those that are objects of the bot's own. Getters are not called: what they make
// (`entity`, `heldItem`, ...) is not looked into.
globalThis.__odysseyBotApi = describeMembers(bot);

function describeMembers(object) {
  const described = {};
  for (const name of memberNames(object)) {
    const property = Object.getOwnPropertyDescriptor(object, name);
    const value = property && "value" in property ? property.value : undefined;
    described[name] = value !== null && typeof value === "object" && !Array.isArray(value) ? memberNames(value) : null;
  }
  return described;
}

function memberNames(object) {
  const names = new Set();
  for (let at = object; at && at !== Object.prototype; at = Object.getPrototypeOf(at)) {
    for (const name of Object.getOwnPropertyNames(at)) if (name !== "constructor") names.add(name);
  }
  return [...names];
}

// The engine takes this function once, then removes it from the global scope.
// Skills in Voyager's format get the bot as Voyager's harness wraps it.
globalThis.__odysseyInvoke = async (name, args, voyagerFormat) => {
  const skill = globalThis[name];
  if (typeof skill !== "function") {
    throw new ReferenceError(`${name} is not a loaded skill`);
  }
  pathfinder.beginRun();
  events.beginRun();
  voyager.resetFailCounters(globalThis);
  return await skill(voyagerFormat ? botForVoyager : bot, ...args);
};

// Atomics.wait blocks the engine thread in native code, where neither a run's time limit nor
// a stop can reach it.
Atomics.wait = () => {
  throw new TypeError("Atomics.wait is not available to skills: it would block the engine past its time limit; await a timer instead");
};

for (const name of ["Deno", "__bootstrap", "__infra", "gc"]) {
  delete globalThis[name];
}
