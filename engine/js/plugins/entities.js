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
}
