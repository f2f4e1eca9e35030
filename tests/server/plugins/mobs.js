// Living things as vanilla has them, as far as odyssey's tests need: `/summon` of any living
// entity type (flying-squid summons only the few minecraft-data classes as "mob"), vanilla
// maximum health, damage from the held weapon through 26.1's attack packet (flying-squid
// listens only for the old one), and death with minecraft-data's loot dropped as items.
// Mobs do not move, fight back, burn or breed.
'use strict'

const { Vec3 } = require('vec3')
const { randomUUID } = require('crypto')

const LIVING = new Set(['mob', 'animal', 'living', 'ambient', 'hostile', 'water_creature', 'passive'])
// Vanilla maximum health; 20 for the rest.
const MAX_HEALTH = {
  zombie: 20, husk: 20, drowned: 20, skeleton: 20, stray: 20, spider: 16, cave_spider: 12, creeper: 20,
  enderman: 40, witch: 26, slime: 16, cow: 10, pig: 10, sheep: 8, chicken: 4, rabbit: 3, horse: 30,
  donkey: 30, mule: 30, llama: 30, camel: 32, turtle: 30, bat: 6, wolf: 8, cat: 10, fox: 10, bee: 10,
  goat: 10, iron_golem: 100, villager: 20, squid: 10, cod: 3, salmon: 3
}
// Vanilla attack damage of held items; a fist does 1.
const ATTACK_DAMAGE = {
  wooden_sword: 4, golden_sword: 4, stone_sword: 5, iron_sword: 6, diamond_sword: 7, netherite_sword: 8,
  wooden_axe: 7, golden_axe: 7, stone_axe: 9, iron_axe: 9, diamond_axe: 9, netherite_axe: 10, trident: 9
}
// Ticks between death and the body's removal, as vanilla's death animation.
const DEATH_TICKS = 20

module.exports.server = function (serv) {
  const { registry } = serv

  // `still`: no gravity. flying-squid's collision misses blocks placed after the world was
  // generated, so a mob summoned onto them would fall through; with no mob AI it stays put.
  serv.spawnLiving = (info, world, position, { still = false } = {}) => {
    const mob = serv.initEntity('mob', info.id, world, position)
    Object.assign(mob, {
      uuid: randomUUID(),
      name: info.name,
      velocity: new Vec3(0, 0, 0),
      pitch: 0,
      yaw: 0,
      headPitch: 0,
      gravity: new Vec3(0, still ? 0 : -20, 0),
      terminalvelocity: new Vec3(27, 27, 27),
      friction: new Vec3(15, 0, 15),
      size: new Vec3(info.width ?? 0.6, info.height ?? 1.8, info.width ?? 0.6),
      health: MAX_HEALTH[info.name] ?? 20,
      metadata: []
    })
    mob.updateAndSpawn()
    return mob
  }

  /** Drops `count` of the item `name` at `position`, to be picked up half a second later. */
  serv.dropItem = (world, position, name, count = 1) => {
    if (count < 1) return
    serv.spawnObject(registry.entitiesByName.item.id, world, position, {
      velocity: new Vec3(0, 2, 0),
      itemId: registry.itemsByName[name].id,
      itemCount: count,
      pickupTime: 500,
      deathTime: 5 * 60 * 1000
    })
  }

  /** Deals damage; at 0 health the mob dies, drops its loot and is removed. */
  serv.hurtLiving = (mob, damage) => {
    if (mob.dead) return
    mob.health -= damage
    if (mob.health > 0) return
    mob.dead = true
    mob._writeOthersNearby('entity_status', { entityId: mob.id, entityStatus: 3 })
    for (const drop of registry.entityLoot?.[mob.name]?.drops ?? []) {
      if (drop.playerKill || Math.random() >= drop.dropChance) continue
      const [min, max] = drop.stackSizeRange
      serv.dropItem(mob.world, mob.position.offset(0, 0.5, 0), drop.item, min + Math.floor(Math.random() * (max - min + 1)))
    }
    // minecraft-data's sheep loot lacks the wool an unsheared sheep drops (vanilla: one, of its colour).
    if (mob.name === 'sheep' && !mob.sheared) serv.dropItem(mob.world, mob.position.offset(0, 0.5, 0), 'white_wool', 1)
    setTimeout(() => {
      mob.destroy()
      delete serv.entities[mob.id]
    }, DEATH_TICKS * 50)
  }

  // After flying-squid's own plugins: this /summon replaces theirs.
  serv.once('asap', () => {
    serv.commands.add({
      base: 'summon',
      info: 'summon a living entity of any type',
      usage: '/summon <entity> [x y z]',
      op: true,
      parse (args, ctx) {
        const parts = args.trim().split(/\s+/)
        if (!parts[0]) return false
        const origin = ctx.player ? ctx.player.position : new Vec3(0, 5, 0)
        const position = parts.length >= 4
          ? new Vec3(...['x', 'y', 'z'].map((axis, i) => serv.posFromString(parts[i + 1], origin[axis])))
          : origin.clone()
        return { name: parts[0].replace(/^minecraft:/, ''), position }
      },
      action ({ name, position }, ctx) {
        const info = registry.entitiesByName[name]
        if (!info || !LIVING.has(info.type)) return `Cannot summon ${name}: no living entity has that name`
        serv.spawnLiving(info, ctx.player?.world ?? serv.overworld, position, { still: true })
      }
    })
  })
}

module.exports.player = function (player, serv) {
  player._client.on('attack', ({ entityId }) => {
    const target = serv.entities[entityId]
    if (!target || target.type !== 'mob') return
    const held = player.inventory.slots[36 + player.heldItemSlot]
    const weapon = held && serv.registry.items[held.type]?.name
    serv.hurtLiving(target, ATTACK_DAMAGE[weapon] ?? 1)
  })
}
