// Bows as vanilla has them, as far as odyssey's skills need. Using a bow (use-item) starts a
// draw, aimed with the packet's rotation; releasing it (the release-use-item action) after at
// least 3 ticks shoots an arrow with vanilla's power for the draw time (full after 20 ticks),
// using up one arrow from the inventory. The arrow is simulated on the server with vanilla's
// motion (speed 3 x power blocks a tick, air drag 0.99, gravity 0.05 a tick) and hits the
// first living entity or solid block on its path; a hit deals vanilla's damage (2 x speed,
// rounded up: 6 at full draw). Arrows are not shown as entities, do not stick or drop, and
// crossbows are not emulated.
'use strict'

const { lookDirection, eyes } = require('../lib/look')

const MIN_DRAW_TICKS = 3
const FULL_DRAW_TICKS = 20
const FLIGHT_TICKS = 100
const DRAG = 0.99
const GRAVITY = 0.05
// Arrows hit what they pass within this margin of, as vanilla inflates hitboxes by 0.3.
const HIT_MARGIN = 0.3
const SUBSTEPS = 8

/** Vanilla's BowItem power for a draw of `ticks`. */
function power (ticks) {
  const seconds = ticks / FULL_DRAW_TICKS
  return Math.min(1, (seconds * seconds + seconds * 2) / 3)
}

module.exports.server = function (serv) {
  const { registry } = serv
  const items = require('../lib/stacks')(registry)

  function takeArrow (player) {
    if (player.gameMode === 1) return true
    const slot = player.inventory.slots.findIndex((item, index) => index >= 9 && item && registry.items[item.type].name === 'arrow')
    if (slot === -1) return false
    const arrow = player.inventory.slots[slot]
    player.inventory.updateSlot(slot, arrow.count > 1 ? items.copy({ ...arrow, count: arrow.count - 1 }, slot) : null)
    return true
  }

  function inside (entity, point) {
    const half = (registry.entitiesByName[entity.name]?.width ?? 0.6) / 2 + HIT_MARGIN
    const height = (registry.entitiesByName[entity.name]?.height ?? 1.8) + HIT_MARGIN
    const p = entity.position
    return Math.abs(point.x - p.x) <= half && Math.abs(point.z - p.z) <= half && point.y >= p.y - HIT_MARGIN && point.y <= p.y + height
  }

  /** Flies an arrow from `start` with `velocity`; the living entity it hits, or null. */
  async function fly (shooter, start, velocity) {
    let position = start
    for (let tick = 0; tick < FLIGHT_TICKS; tick++) {
      for (let step = 1; step <= SUBSTEPS; step++) {
        const point = position.plus(velocity.scaled(step / SUBSTEPS))
        const block = await shooter.world.getBlock(point.floored())
        if (block && block.boundingBox === 'block') return null
        const target = Object.values(serv.entities).find((entity) => entity.type === 'mob' && !entity.dead && inside(entity, point))
        if (target) return target
      }
      position = position.plus(velocity)
      velocity = velocity.scaled(DRAG).offset(0, -GRAVITY, 0)
    }
    return null
  }

  serv.drawBow = (player, hand, rotation) => {
    if (items.held(player, hand)?.name !== 'bow') return
    player.drawing = { since: Date.now(), direction: lookDirection(player, rotation) }
  }

  serv.releaseBow = async (player) => {
    const drawing = player.drawing
    player.drawing = null
    if (!drawing || items.held(player)?.name !== 'bow') return
    const ticks = (Date.now() - drawing.since) / 50
    if (ticks < MIN_DRAW_TICKS || !takeArrow(player)) return
    const speed = 3 * power(ticks)
    const target = await fly(player, eyes(player), drawing.direction.scaled(speed))
    if (target) serv.hurtLiving(target, Math.ceil(2 * speed))
  }
}

module.exports.player = function (player, serv) {
  player._client.on('use_item', ({ hand, rotation }) => serv.drawBow(player, hand, rotation))
  // 26.1's release-use-item is the player-action packet's status 5.
  player._client.on('block_dig', ({ status }) => {
    if (status === 5) serv.releaseBow(player).catch((err) => console.error('archery:', err))
  })
}
