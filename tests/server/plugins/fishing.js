// Fishing as vanilla has it, as far as odyssey's skills need. Using a fishing rod (use-item)
// casts a bobber (a `fishing_bobber` entity owned by the player) onto the first block the look
// ray meets within reach; on water, a fish bites after 2-6 s and stays on for about a second
// (the bobber's `biting` metadata, index 9, true), then the wait starts again. Using the rod
// again reels in: during a bite the catch (cod, or salmon one time in four) goes into the
// inventory; either way the bobber is removed. Treasure, junk, enchantments and the rod's
// durability are not emulated.
'use strict'

const { Vec3 } = require('vec3')
const { lookedAtBlock } = require('../lib/look')

const BITE_AFTER_MS = [2000, 6000]
const BITE_LASTS_MS = 1200
const BITING_INDEX = 9

module.exports.server = function (serv) {
  const { registry } = serv
  const items = require('../lib/stacks')(registry)

  function spawnBobber (player, position, onWater) {
    const bobber = serv.initEntity('object', registry.entitiesByName.fishing_bobber.id, player.world, position)
    Object.assign(bobber, {
      uuid: require('crypto').randomUUID(),
      name: 'fishing_bobber',
      data: player.id,
      velocity: new Vec3(0, 0, 0),
      pitch: 0,
      yaw: 0,
      gravity: new Vec3(0, 0, 0),
      terminalvelocity: new Vec3(0, 0, 0),
      friction: new Vec3(0, 0, 0),
      size: new Vec3(0.25, 0.25, 0.25),
      metadata: []
    })
    bobber.updateAndSpawn()
    const setBiting = (biting) => {
      bobber.biting = biting
      bobber._writeOthersNearby('entity_metadata', { entityId: bobber.id, metadata: [{ key: BITING_INDEX, type: 'boolean', value: biting }] })
    }
    const waitForBite = () => {
      const [min, max] = BITE_AFTER_MS
      bobber.timer = setTimeout(() => {
        setBiting(true)
        bobber.timer = setTimeout(() => { setBiting(false); waitForBite() }, BITE_LASTS_MS)
      }, min + Math.random() * (max - min))
    }
    if (onWater) waitForBite()
    return bobber
  }

  function reelIn (player) {
    const bobber = player.bobber
    player.bobber = null
    clearTimeout(bobber.timer)
    if (bobber.biting) items.give(player, Math.random() < 0.25 ? 'salmon' : 'cod')
    bobber.destroy()
    delete serv.entities[bobber.id]
  }

  serv.useFishingRod = async (player, hand, rotation) => {
    if (items.held(player, hand)?.name !== 'fishing_rod') return
    if (player.bobber) return reelIn(player)
    const hit = await lookedAtBlock(player, rotation)
    if (!hit) return
    const onWater = registry.blocks[hit.block.type].name === 'water'
    player.bobber = spawnBobber(player, hit.block.position.offset(0.5, onWater ? 0.9 : 1, 0.5), onWater)
  }
}

module.exports.player = function (player, serv) {
  player._client.on('use_item', ({ hand, rotation }) => {
    serv.useFishingRod(player, hand, rotation).catch((err) => console.error('fishing:', err))
  })
}
