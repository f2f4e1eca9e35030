// Other entities: `bot.entities`, `bot.nearestEntity`, and acting on them.
export function inject(bot, ops, { Vec3 }) {
  const toEntity = (raw) => {
    const info = bot.registry.entitiesByName[raw.name];
    return {
      id: raw.id,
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
    };
  };
  const entities = () => ops.op_odyssey_entities().map(toEntity);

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
