// `bot.registry` (also the global `mcData`): minecraft-data's tables for 26.1, built from
// the registry the binary carries, on first use only.
export function inject(bot, ops) {
  let registry;
  Object.defineProperty(bot, "registry", {
    get: () => registry ??= build(JSON.parse(ops.op_odyssey_registry())),
    enumerable: true,
  });
}

function build(raw) {
  const byName = (list) => {
    const table = Object.fromEntries(list.map((entry) => [entry.name, entry]));
    // Old names resolve too, without showing up when the table is listed.
    for (const [alias, name] of Object.entries(raw.aliases)) {
      if (table[name] && !(alias in table)) {
        Object.defineProperty(table, alias, { value: table[name], enumerable: false });
      }
    }
    return table;
  };
  const byId = (list) => Object.fromEntries(list.map((entry) => [entry.id, entry]));
  return {
    version: {
      minecraftVersion: raw.version,
      majorVersion: raw.version,
      dataVersion: raw.dataVersion,
      version: raw.protocolVersion,
    },
    items: byId(raw.items),
    itemsByName: byName(raw.items),
    itemsArray: raw.items,
    blocks: byId(raw.blocks),
    blocksByName: byName(raw.blocks),
    blocksArray: raw.blocks,
    foods: byId(raw.foods),
    foodsByName: byName(raw.foods),
    foodsArray: raw.foods,
    entities: byId(raw.entities),
    entitiesByName: byName(raw.entities),
    entitiesArray: raw.entities,
    recipes: raw.recipes,
  };
}
