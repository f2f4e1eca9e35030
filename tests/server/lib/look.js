// Where a player looks, for the plugins that act along its look (buckets, fishing rods, bows).
'use strict'

const { Vec3 } = require('vec3')

const EYE_HEIGHT = 1.62
const REACH = 5

/** The unit vector of a look: a use packet's rotation (`{x: yaw, y: pitch}`, degrees) or the player's own. */
function lookDirection (player, rotation) {
  const yaw = (rotation?.x ?? player.yaw) * Math.PI / 180
  const pitch = (rotation?.y ?? player.pitch) * Math.PI / 180
  return new Vec3(-Math.sin(yaw) * Math.cos(pitch), -Math.sin(pitch), Math.cos(yaw) * Math.cos(pitch))
}

const eyes = (player) => player.position.offset(0, EYE_HEIGHT, 0)

/**
 * The first block other than air along the look within reach, and the air cell the ray
 * crossed just before it (where a poured fluid goes); null when the ray meets nothing.
 */
async function lookedAtBlock (player, rotation) {
  const direction = lookDirection(player, rotation)
  const from = eyes(player)
  let before = from.floored()
  for (let travelled = 0; travelled <= REACH; travelled += 0.05) {
    const cell = from.plus(direction.scaled(travelled)).floored()
    const block = await player.world.getBlock(cell)
    if (block.type !== 0) return { block, before }
    before = cell
  }
  return null
}

module.exports = { lookDirection, lookedAtBlock, eyes }
