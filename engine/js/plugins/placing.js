// Placing blocks: `placeBlock` puts the held block against a face of a block in the world.

export function inject(bot, ops, { Vec3 }) {
  /** Places the held block against `faceVector` of `referenceBlock`, e.g. new Vec3(0, 1, 0). */
  bot.placeBlock = async (referenceBlock, faceVector) => {
    if (!referenceBlock || !referenceBlock.position) {
      throw new TypeError("bot.placeBlock expects a reference block, e.g. bot.blockAt(position)");
    }
    await ops.op_odyssey_place_block(new Vec3(referenceBlock.position).floored(), faceName(faceVector));
  };
}

const FACES = { "0,-1,0": "down", "0,1,0": "up", "0,0,-1": "north", "0,0,1": "south", "-1,0,0": "west", "1,0,0": "east" };

function faceName(vector) {
  const face = vector && FACES[`${vector.x},${vector.y},${vector.z}`];
  if (!face) {
    throw new TypeError("placeBlock: the face must be a unit vector such as new Vec3(0, 1, 0)");
  }
  return face;
}
