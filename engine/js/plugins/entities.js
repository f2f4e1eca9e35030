// Other entities: `bot.entities`, `bot.nearestEntity`, and acting on them.
export function inject(bot, ops, shared) {
  const { Vec3 } = shared;
  // One object per entity for as long as it is in view, as Mineflayer keeps them: skills
  // compare entities with === (Voyager's waitForMobRemoved, `list.includes(entity)`).
  const known = new Map();
  const KNOWN_LIMIT = 4096;
  const toEntity = (raw) => {
    const fresh = describe(raw);
    const existing = known.get(raw.id);
    if (existing && existing.name === fresh.name) return Object.assign(existing, fresh);
    known.set(raw.id, fresh);
    return fresh;
  };
  // The entity as it was last seen, for the events about it (entityGone); forgotten after.
  shared.knownEntity = (id) => known.get(id);
  shared.forgetEntity = (id) => known.delete(id);
  const describe = (raw) => {
    const info = bot.registry.entitiesByName[raw.name];
    return {
      id: raw.id,
      uuid: raw.uuid ?? undefined,
      name: raw.name,
      displayName: info?.displayName ?? raw.name,
      type: raw.name === "player" ? "player" : info?.type ?? "other",
      username: raw.username ?? undefined,
      position: new Vec3(raw.position),
      velocity: new Vec3(raw.velocity),
      health: raw.health ?? undefined,
      height: info?.height,
      width: info?.width,
      // A dropped item's stack, as Mineflayer's entity.getDroppedItem() gives it.
      getDroppedItem: () => raw.item ?? null,
      // A fishing bobber's bite (vanilla's bobber metadata), which `bot.fish` waits for.
      biting: raw.biting ?? undefined,
    };
  };
  const entities = () => {
    const listed = ops.op_odyssey_entities().map(toEntity);
    // Entities leave through entityGone; this bounds what an unheard departure leaves behind.
    if (known.size > KNOWN_LIMIT) {
      const live = new Set(listed.map((entity) => entity.id));
      for (const id of known.keys()) if (!live.has(id)) known.delete(id);
    }
    return listed;
  };

  Object.defineProperty(bot, "entities", {
    get: () => Object.fromEntries(entities().map((entity) => [entity.id, entity])),
    enumerable: true,
  });

  /** The nearest entity that `filter` accepts, or null. */
  bot.nearestEntity = (filter = () => true) => {
    const here = bot.entity.position;
    let best = null;
    let bestDistance = Infinity;
    for (const entity of entities()) {
      const distance = entity.position.distanceTo(here);
      if (distance < bestDistance && filter(entity)) {
        best = entity;
        bestDistance = distance;
      }
    }
    return best;
  };

  const entityId = (entity, method) => {
    if (!entity || typeof entity.id !== "number") {
      throw new TypeError(`bot.${method} expects an entity, e.g. bot.nearestEntity()`);
    }
    return entity.id;
  };
  bot.attack = async (entity) => {
    await ops.op_odyssey_attack(entityId(entity, "attack"));
  };
  bot.activateEntity = async (entity) => {
    await ops.op_odyssey_interact(entityId(entity, "activateEntity"));
  };
  bot.useOn = async (entity) => {
    await ops.op_odyssey_interact(entityId(entity, "useOn"));
  };

  /** Right-click a vehicle with `activateEntity` to get in; these steer it and get out. */
  bot.moveVehicle = async (left, forward) => {
    await ops.op_odyssey_steer_vehicle(Number(left), Number(forward));
  };
  bot.dismount = async () => {
    await ops.op_odyssey_dismount();
  };

  /**
   * Casts the fishing rod held, waits for a bite on the bobber, reels in and resolves once
   * the catch is in the inventory, as Mineflayer's `fish()` does (no time limit of its own).
   */
  bot.fish = async () => {
    if (bot.heldItem?.name !== "fishing_rod") throw new Error("cannot fish: the bot holds no fishing_rod");
    const own = () => bot.nearestEntity((entity) => entity.name === "fishing_bobber" &&
      entity.position.distanceTo(bot.entity.position) < FISHING_RANGE);
    const carried = () => bot.inventory.items().reduce((sum, item) => sum + item.count, 0);
    const before = carried();
    await bot.activateItem();
    let bobber = own();
    for (let tick = 0; tick < CAST_TICKS && !bobber; tick++) {
      await bot.waitForTicks(1);
      bobber = own();
    }
    if (!bobber) throw new Error("cannot fish: the cast bobber never appeared (is there water in front?)");
    while (!bobber.biting) {
      await bot.waitForTicks(1);
      bobber = own();
      if (!bobber) throw new Error("fishing stopped: the bobber is gone");
    }
    await bot.activateItem();
    for (let tick = 0; tick < CATCH_TICKS; tick++) {
      if (carried() > before) return;
      await bot.waitForTicks(1);
    }
    throw new Error("reeled in, but no catch reached the inventory");
  };
}

// A bobber lands within a rod's cast of the bot, within two seconds; the catch flies back in
// under two seconds more.
const FISHING_RANGE = 32;
const CAST_TICKS = 40;
const CATCH_TICKS = 60;
