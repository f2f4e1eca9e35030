// Farm animals as vanilla has them, as far as odyssey's skills need. Right-clicking an animal
// (26.1's interact packet) with its breeding food puts an adult in love for 30 s (entity event
// 18, the hearts) and uses up one item; two of a kind in love within 8 blocks make a baby beside
// them and wait 5 minutes before breeding again. Shears shear an unsheared adult sheep, which
// drops 1-3 white wool; a bucket on a cow gives a milk bucket. On the generated world, herds of
// cows, pigs, sheep and chickens stand on the grass around the spawn (same seed, same herds); on
// the vanilla world each herd is of a passive mob its biome spawns (lib/vanilla/biomes.js: cows,
// sheep, pigs and chickens on grassland, wolves and foxes in taiga, rabbits in deserts, ...).
// Babies never grow up, sheared sheep keep bare, and animals do not follow food or wander.
'use strict'

const { Vec3 } = require('vec3')
const generator = require('../lib/world-generator')

const SEEDS = ['wheat_seeds', 'melon_seeds', 'pumpkin_seeds', 'beetroot_seeds', 'torchflower_seeds', 'pitcher_pod']
// Vanilla's breeding foods (the `*_food` item tags).
const BREEDING_FOOD = {
  cow: ['wheat'],
  mooshroom: ['wheat'],
  sheep: ['wheat'],
  goat: ['wheat'],
  pig: ['carrot', 'potato', 'beetroot'],
  chicken: SEEDS,
  rabbit: ['carrot', 'golden_carrot', 'dandelion'],
  horse: ['golden_carrot', 'golden_apple', 'enchanted_golden_apple'],
  donkey: ['golden_carrot', 'golden_apple', 'enchanted_golden_apple'],
  llama: ['hay_block'],
  camel: ['cactus'],
  turtle: ['seagrass'],
  wolf: ['beef', 'porkchop', 'chicken', 'mutton', 'rabbit', 'cooked_beef', 'cooked_porkchop'],
  cat: ['cod', 'salmon']
}
const LOVE_TICKS = 600
const BREED_COOLDOWN_TICKS = 6000
const PARTNER_RANGE = 8
const IN_LOVE_EVENT = 18
// Herds on the generated world: [type, herds, animals per herd].
const HERDS = [['cow', 2, 3], ['sheep', 2, 3], ['pig', 2, 3], ['chicken', 2, 3]]
const HERD_RING = [10, 40]
// Herds in the ring around the vanilla world's spawn; beyond it, lib/vanilla/herds.js says
// which chunks have one.
const VANILLA_HERDS = 8

module.exports.server = function (serv, settings) {
  const { registry } = serv
  const items = require('../lib/stacks')(registry)
  // Game time in ticks, from the wall clock: flying-squid keeps no tick counter of its own.
  const ticks = () => Date.now() / 50

  function breed (player, animal, hand) {
    const food = items.held(player, hand)
    if (!food || !BREEDING_FOOD[animal.name]?.includes(food.name) || animal.baby) return false
    if (animal.loveUntil > ticks() || animal.breedAgain > ticks()) return false
    items.useHeld(player, hand)
    animal.loveUntil = ticks() + LOVE_TICKS
    animal._writeOthersNearby('entity_status', { entityId: animal.id, entityStatus: IN_LOVE_EVENT })
    const partner = Object.values(serv.entities).find((other) => other !== animal && other.name === animal.name &&
      !other.dead && !other.baby && other.loveUntil > ticks() && other.position.distanceTo(animal.position) <= PARTNER_RANGE)
    if (!partner) return true
    for (const parent of [animal, partner]) {
      parent.loveUntil = 0
      parent.breedAgain = ticks() + BREED_COOLDOWN_TICKS
    }
    const baby = serv.spawnLiving(registry.entitiesByName[animal.name], animal.world, animal.position.plus(partner.position).scaled(0.5))
    baby.baby = true
    return true
  }

  function shear (player, sheep, hand) {
    if (sheep.name !== 'sheep' || items.held(player, hand)?.name !== 'shears' || sheep.sheared || sheep.baby) return false
    sheep.sheared = true
    serv.dropItem(sheep.world, sheep.position.offset(0, 1, 0), 'white_wool', 1 + Math.floor(Math.random() * 3))
    return true
  }

  function milk (player, cow, hand) {
    if (!['cow', 'mooshroom', 'goat'].includes(cow.name) || items.held(player, hand)?.name !== 'bucket' || cow.baby) return false
    items.exchangeHeld(player, hand, 'milk_bucket')
    return true
  }

  serv.interactWithAnimal = (player, animal, hand) =>
    shear(player, animal, hand) || milk(player, animal, hand) || breed(player, animal, hand)

  const generatorName = String(settings.generation?.name ?? '')
  if (generatorName.endsWith('world-generator.js')) {
    // start.js waits for these before it says the server is ready.
    serv.readyTasks = serv.readyTasks ?? []
    serv.readyTasks.push(new Promise((resolve, reject) => {
      serv.once('pluginsReady', () => placeHerds(Number(settings.generation.options?.seed ?? 1)).then(resolve, reject))
    }))
  } else if (generatorName.endsWith('vanilla-generator.js')) {
    const options = settings.generation.options ?? {}
    serv.readyTasks = serv.readyTasks ?? []
    serv.readyTasks.push(new Promise((resolve, reject) => {
      serv.once('pluginsReady', () => placeVanillaHerds(options.worldSeed ?? options.seed ?? 1).then(resolve, reject))
    }))
  }

  async function placeHerds (seed) {
    const rand = generator.random(seed ^ 0x5eed)
    const world = serv.overworld
    const grass = registry.blocksByName.grass_block.id
    const free = async (x, z) => (await world.getBlock(new Vec3(x, generator.SURFACE, z))).type === grass &&
      (await world.getBlock(new Vec3(x, generator.SURFACE + 1, z))).type === 0 &&
      (await world.getBlock(new Vec3(x, generator.SURFACE + 2, z))).type === 0
    for (const [name, herds, size] of HERDS) {
      for (let h = 0; h < herds; h++) {
        const angle = rand() * 2 * Math.PI
        const distance = HERD_RING[0] + rand() * (HERD_RING[1] - HERD_RING[0])
        const cx = Math.floor(generator.SPAWN.x + Math.cos(angle) * distance)
        const cz = Math.floor(generator.SPAWN.z + Math.sin(angle) * distance)
        for (let a = 0, tries = 0; a < size && tries < 20; tries++) {
          const x = cx + Math.floor(rand() * 5) - 2
          const z = cz + Math.floor(rand() * 5) - 2
          if (!(await free(x, z))) continue
          serv.spawnLiving(registry.entitiesByName[name], world, new Vec3(x + 0.5, generator.SURFACE + 1, z + 0.5))
          a++
        }
      }
    }
  }

  // Herds in a ring around the vanilla world's spawn, each of a mob the biome at its centre
  // spawns, standing on the ground the server's own chunks have there (no water, no tree).
  async function placeVanillaHerds (seed) {
    const vanilla = require('../lib/vanilla-generator').worldFor(registry, seed)
    const { stream } = require('../lib/vanilla/random')
    const { herdAt, chunkHerd } = require('../lib/vanilla/herds')
    const spawn = vanilla.findSpawn()
    const rand = stream(seed, 'herds')
    const world = serv.overworld
    const p = new Vec3(0, 0, 0)
    const groundIn = (column, x, z) =>
      vanilla.groundAt((lx, y, lz) => column.getBlockStateId(p.set(lx, y, lz)), x & 15, z & 15)
    const groundAt = async (x, z) => groundIn(await world.getColumn(Math.floor(x / 16), Math.floor(z / 16)), x, z)
    for (let h = 0; h < VANILLA_HERDS; h++) {
      const angle = rand() * 2 * Math.PI
      const distance = HERD_RING[0] + rand() * (HERD_RING[1] - HERD_RING[0])
      const cx = Math.floor(spawn.x + Math.cos(angle) * distance)
      const cz = Math.floor(spawn.z + Math.sin(angle) * distance)
      const herd = herdAt(vanilla, rand, cx, cz)
      if (herd) await placeHerd(herd, rand, cx, cz, groundAt)
    }
    // Beyond the ring, a chunk gets its herd the first time it is sent to a player (the
    // player part below), so a bot that explores finds animals as it would in vanilla.
    const populated = new Set()
    const ringChunks = Math.ceil((HERD_RING[1] + 2) / 16)
    const spawnChunk = { x: Math.floor(spawn.x / 16), z: Math.floor(spawn.z / 16) }
    serv.populateChunkHerd = async (chunkX, chunkZ, column) => {
      const key = `${chunkX},${chunkZ}`
      if (populated.has(key)) return
      populated.add(key)
      if (Math.max(Math.abs(chunkX - spawnChunk.x), Math.abs(chunkZ - spawnChunk.z)) <= ringChunks) return
      const herd = chunkHerd(vanilla, seed, chunkX, chunkZ)
      if (herd) await placeHerd(herd, herd.rand, herd.x, herd.z, async (x, z) => groundIn(column, x, z))
    }
  }

  // `herd.size` animals of `herd.name` within two blocks of (cx, cz), each on the ground
  // `groundAt` finds.
  async function placeHerd (herd, rand, cx, cz, groundAt) {
    for (let a = 0, tries = 0; a < herd.size && tries < 20; tries++) {
      const x = cx + Math.floor(rand() * 5) - 2
      const z = cz + Math.floor(rand() * 5) - 2
      const ground = await groundAt(x, z)
      if (!ground) continue
      serv.spawnLiving(registry.entitiesByName[herd.name], serv.overworld, new Vec3(x + 0.5, ground.y + 1, z + 0.5))
      a++
    }
  }
}

// A client sends each right-click on an entity twice (vanilla's interact-at, then interact, in
// one packet shape since 26.1): the second of a pair counts as the same click.
const DOUBLE_CLICK_MS = 50

module.exports.player = function (player, serv) {
  player.on('sendChunk_done', ({ x, z, chunk }) => {
    serv.populateChunkHerd?.(x, z, chunk).catch((err) => serv.log?.(`[animals] chunk ${x},${z}: ${err.message}`))
  })
  let last = { target: null, at: 0 }
  player._client.on('use_entity', ({ target, hand }) => {
    const at = Date.now()
    if (last.target === target && at - last.at < DOUBLE_CLICK_MS) return
    last = { target, at }
    const animal = serv.entities[target]
    if (!animal || animal.type !== 'mob' || animal.dead) return
    serv.interactWithAnimal(player, animal, hand)
  })
}
