// What the bot knows of the world: `blockAt`, `findBlocks` / `findBlock`, `bot.world`.

export function inject(bot, ops, { Vec3 }) {
  bot.blockAt = (point) => {
    const position = new Vec3(point).floored();
    const block = ops.op_odyssey_block_at(position);
    if (block === null) return null;
    const { properties, ...fields } = block;
    // Mineflayer's Block carries its registry facts; skills test `boundingBox` for solidity.
    const data = bot.registry.blocks[fields.type];
    return {
      ...fields,
      displayName: data?.displayName,
      boundingBox: data?.boundingBox ?? "block",
      hardness: data?.hardness,
      diggable: data?.diggable,
      transparent: data?.transparent,
      material: data?.material,
      position,
      getProperties: () => typedProperties(properties),
      /** `{id, name}`, looked up when read. */
      get biome() {
        return ops.op_odyssey_biome_at(position);
      },
    };
  };

  /**
   * Positions of blocks matching `matching` (a name or block id, a list of them, or a
   * predicate over blocks), nearest first: Mineflayer's findBlocks over the loaded chunks.
   * A predicate is asked once per block state (as Mineflayer does), not per position.
   */
  // prismarine-world's read methods, as Mineflayer's `bot.world` has them synchronously:
  // Voyager's primitives pass it to GoalLookAtBlock and GoalPlaceBlock, and read blocks
  // through it.
  bot.world = {
    getBlock: (position) => bot.blockAt(position),
    getBlockStateId: (position) => bot.blockAt(position)?.stateId,
    getBlockType: (position) => bot.blockAt(position)?.type,
    getBlockName: (position) => bot.blockAt(position)?.name,
    getBiome: (position) => bot.blockAt(position)?.biome?.id,
  };

  bot.findBlocks = ({ matching, maxDistance = 16, count = 1 } = {}) => {
    let list;
    if (typeof matching === "function") {
      list = ops.op_odyssey_block_states(maxDistance)
        .filter(({ properties, ...block }) => matching({ ...block, getProperties: () => typedProperties(properties) }))
        .map((block) => ({ state: block.stateId }));
      if (list.length === 0) return [];
    } else {
      list = (Array.isArray(matching) ? matching : [matching]).filter((m) => m !== undefined);
      if (list.length === 0 || list.some((m) => typeof m !== "string" && typeof m !== "number")) {
        throw new TypeError("findBlocks: matching must be a block name or id, a list of them, or a function");
      }
    }
    return ops.op_odyssey_find_blocks({ matching: list, maxDistance, count })
      .map((position) => new Vec3(position));
  };

  bot.findBlock = (options = {}) => {
    const [position] = bot.findBlocks({ ...options, count: 1 });
    return position === undefined ? null : bot.blockAt(position);
  };
}

/** Mineflayer's getProperties(): numbers and booleans as such, other values as strings. */
function typedProperties(raw) {
  const typed = {};
  for (const [name, value] of Object.entries(raw ?? {})) {
    typed[name] = value === "true" ? true : value === "false" ? false : /^-?\d+$/.test(value) ? Number(value) : value;
  }
  return typed;
}
