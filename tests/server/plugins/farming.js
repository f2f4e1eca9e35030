// Tilling, planting and buckets as vanilla has them, as far as odyssey's skills need. A hoe used
// on the top or a side of grass, dirt, a dirt path or coarse dirt with air above tills it into
// farmland (coarse dirt into dirt). Seeds (wheat, beetroot, melon, pumpkin seeds, a carrot, a
// potato) used on the top of farmland with air above plant their crop at age 0 and use up one.
// An empty bucket used (26.1's use-item packet) towards a water or lava source within 5
// blocks, the first block the look ray meets, takes it up; a full bucket pours its source into
// the cell in front of the first block the ray meets and gives the empty bucket back. Crops do not grow and farmland does not dry out.
'use strict'

const { lookedAtBlock } = require('../lib/look')

const TILLABLE = { grass_block: 'farmland', dirt: 'farmland', dirt_path: 'farmland', coarse_dirt: 'dirt' }
const CROPS = {
  wheat_seeds: 'wheat',
  beetroot_seeds: 'beetroots',
  melon_seeds: 'melon_stem',
  pumpkin_seeds: 'pumpkin_stem',
  carrot: 'carrots',
  potato: 'potatoes'
}
const FILLED = { water: 'water_bucket', lava: 'lava_bucket' }
const UP = 1
const DOWN = 0

module.exports.server = function (serv) {
  const { registry } = serv
  const items = require('../lib/stacks')(registry)
  const idOf = (name) => registry.blocksByName[name].id

  serv.once('asap', () => {
    for (const [ground, tilled] of Object.entries(TILLABLE)) {
      serv.onBlockInteraction(ground, async ({ block, player }) => {
        if (!items.held(player)?.name.endsWith('_hoe') || block.direction === DOWN) return false
        const above = await player.world.getBlock(block.position.offset(0, 1, 0))
        if (above.type !== 0) return false
        serv.setBlock(player.world, block.position, registry.blocksByName[tilled].defaultState)
        return true
      })
    }
    for (const [seed, crop] of Object.entries(CROPS)) {
      serv.onItemPlace(seed, async ({ player, referencePosition, direction }) => {
        const ground = await player.world.getBlock(referencePosition)
        const above = await player.world.getBlock(referencePosition.offset(0, 1, 0))
        if (ground.type !== idOf('farmland') || direction !== UP || above.type !== 0) return { id: -1 }
        // Age 0 is the crop's lowest state; flying-squid then uses up the seed.
        return { id: idOf(crop), data: 0 }
      })
    }
  })

  /** Vanilla's bucket use: an empty one takes up the source looked at, a full one pours. */
  serv.useBucket = async (player, hand, rotation) => {
    const bucket = items.held(player, hand)?.name
    const poured = Object.keys(FILLED).find((fluid) => FILLED[fluid] === bucket)
    if (bucket !== 'bucket' && !poured) return
    const hit = await lookedAtBlock(player, rotation)
    if (!hit) return
    if (poured) {
      serv.setBlock(player.world, hit.before, registry.blocksByName[poured].defaultState)
      items.exchangeHeld(player, hand, 'bucket')
      return
    }
    const fluid = registry.blocks[hit.block.type].name
    if (!FILLED[fluid] || Number(hit.block.getProperties().level) !== 0) return
    serv.setBlock(player.world, hit.block.position, 0)
    items.exchangeHeld(player, hand, FILLED[fluid])
  }
}

module.exports.player = function (player, serv) {
  player._client.on('use_item', ({ hand, rotation }) => {
    serv.useBucket(player, hand, rotation).catch((err) => console.error('bucket:', err))
  })
}
