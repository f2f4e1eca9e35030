// Checks of the vanilla-like world's herds beyond the spawn (lib/vanilla/herds.js, placed by
// plugins/animals.js as chunks are first sent): about one chunk in ten has one, each of a mob
// its biome spawns in vanilla, in vanilla's group sizes (at most 4), the same for a seed every
// time; and on every seed a bot that explores can come upon cows.
// Run: node --test tests/server/test/ (or `npm test` in tests/server).
'use strict'

const test = require('node:test')
const assert = require('node:assert')
const registry = require('prismarine-registry')('26.1')
const generation = require('../lib/vanilla-generator')
const { BIOMES } = require('../lib/vanilla/biomes')
const { chunkHerd, HERD_SIZE, CHUNK_HERD_CHANCE } = require('../lib/vanilla/herds')

// A square of chunks this many across around the spawn (384 blocks: a few minutes' walk).
const ACROSS = 24

function herdsAround (seed) {
  const world = generation.worldFor(registry, seed)
  const spawn = world.findSpawn()
  const [sx, sz] = [Math.floor(spawn.x / 16), Math.floor(spawn.z / 16)]
  const herds = []
  let chunks = 0
  let withMobs = 0
  for (let dx = -ACROSS / 2; dx < ACROSS / 2; dx++) {
    for (let dz = -ACROSS / 2; dz < ACROSS / 2; dz++) {
      const [chunkX, chunkZ] = [sx + dx, sz + dz]
      chunks++
      if (BIOMES[world.biomeAt(chunkX * 16 + 8, chunkZ * 16 + 8)].mobs.length > 0) withMobs++
      const herd = chunkHerd(world, seed, chunkX, chunkZ)
      if (herd) herds.push({ ...herd, chunkX, chunkZ, biome: world.biomeAt(herd.x, herd.z) })
    }
  }
  return { world, herds, chunks, withMobs }
}

for (const seed of [1, 2, 3, 4, 5]) {
  test(`seed ${seed}: herds in about one chunk in ten, each of a mob its biome spawns`, () => {
    const { herds, withMobs } = herdsAround(seed)
    // Chunks whose biome spawns nothing (oceans, peaks) have none; of the rest, the chance.
    const share = herds.length / withMobs
    assert.ok(Math.abs(share - CHUNK_HERD_CHANCE) < 0.04, `${herds.length} herds in ${withMobs} chunks: ${share}`)
    for (const herd of herds) {
      const mob = BIOMES[herd.biome].mobs.find(([name]) => name === herd.name)
      assert.ok(mob, `${herd.name} does not spawn in ${herd.biome}`)
      const [, , smallest, largest] = mob
      assert.ok(herd.size >= Math.min(smallest, HERD_SIZE) && herd.size <= Math.min(largest, HERD_SIZE), `${herd.name} x${herd.size}`)
      assert.strictEqual(Math.floor(herd.x / 16), herd.chunkX)
      assert.strictEqual(Math.floor(herd.z / 16), herd.chunkZ)
    }
    assert.ok(herds.some((herd) => herd.name === 'cow'), `no cow in ${herds.map((h) => h.name).join(', ')}`)
  })
}

test('a chunk has the same herd whenever it is asked for', () => {
  const world = generation.worldFor(registry, 3)
  for (let chunkX = -20; chunkX < 20; chunkX += 3) {
    for (let chunkZ = -20; chunkZ < 20; chunkZ += 3) {
      const strip = (herd) => herd && { name: herd.name, size: herd.size, x: herd.x, z: herd.z }
      assert.deepStrictEqual(strip(chunkHerd(world, 3, chunkX, chunkZ)), strip(chunkHerd(world, 3, chunkX, chunkZ)))
    }
  }
})
