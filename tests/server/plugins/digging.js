// Digging as vanilla has it, where flying-squid differs:
// - A block that breaks at once (hardness 0: flowers, grass, sugar cane, crops, ...) breaks on
//   the start of the dig: vanilla clients send no finish for those, and flying-squid waits for one.
// - Loot for every block: minecraft-data 3.119's tables for 26.1 lack the blocks added or
//   renamed since 1.20 (short grass, pale oak, ...), on which flying-squid's dig fails. Short
//   grass drops wheat seeds (vanilla: one time in eight); the others drop themselves when an
//   item has their name. Drops of items 26.1 no longer has (`grass`) are left out. As before,
//   flying-squid drops each entry once, whatever its chance: short grass always gives a seed.
// - Tool-dependent drops: a block that needs a tool to be harvested (stone and ores a pickaxe of
//   a high enough tier, snow a shovel, ...: minecraft-data's `harvestTools`) drops nothing when
//   dug with anything else; flying-squid drops every block's loot whatever the player holds.
'use strict'

const { Vec3 } = require('vec3')

const START = 0
const FINISH = 2
// flying-squid reads the block of a dig asynchronously; the finish must come after the start.
const FINISH_AFTER_MS = 50

const SHORT_GRASS_SEEDS = { item: 'wheat_seeds', dropChance: 1, stackSizeRange: [1, 1] }

module.exports.server = function (serv) {
  const { registry } = serv
  for (const block of registry.blocksArray) {
    const loot = registry.blockLoot[block.name]
    if (loot) {
      loot.drops = loot.drops.filter((drop) => registry.itemsByName[drop.item])
    } else if (block.name === 'short_grass') {
      registry.blockLoot[block.name] = { block: block.name, drops: [SHORT_GRASS_SEEDS] }
    } else {
      const itself = registry.itemsByName[block.name] ? [{ item: block.name, dropChance: 1, stackSizeRange: [1, 1] }] : []
      registry.blockLoot[block.name] = { block: block.name, drops: itself }
    }
  }
}

module.exports.player = function (player, serv) {
  const { registry } = serv
  player._client.on('block_dig', async (packet) => {
    if (packet.status !== START || player.gameMode === 1) return
    const block = await player.world.getBlock(new Vec3(packet.location.x, packet.location.y, packet.location.z))
    if (block.type !== 0 && registry.blocks[block.type]?.hardness === 0) {
      setTimeout(() => player._client.emit('block_dig', { ...packet, status: FINISH }), FINISH_AFTER_MS)
    }
  })
  // flying-squid's 'dug' behaviour hands its data to listeners before it drops the loot.
  player.on('dug', (data) => {
    const tools = registry.blocks[data.block.type]?.harvestTools
    const held = player.inventory.slots[36 + player.heldItemSlot]
    if (tools && !(held && tools[held.type])) data.dropBlock = false
  })
}
