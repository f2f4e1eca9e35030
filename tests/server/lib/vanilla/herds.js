// The vanilla-like world's herds (plugins/animals.js places them): which passive mob the biome
// at a place spawns and how many, by vanilla's creature spawn lists, weights and group sizes
// (lib/vanilla/biomes.js), and which chunks beyond the spawn get a herd of their own.
'use strict'

const { BIOMES } = require('./biomes')
const { stream, weighted, between } = require('./random')

// Herds are kept this small (vanilla's of 4 to 6 cost the server's entity tick more than the
// tests need).
const HERD_SIZE = 4
// The share of chunks that get a herd when first sent to a player: vanilla's creature spawn
// probability at chunk generation (MobSpawnSettings' default of 0.1, which most biomes keep;
// https://minecraft.wiki/w/Mob_spawning#Chunk_generation).
const CHUNK_HERD_CHANCE = 0.1

/** The herd the biome at (x, z) spawns, drawn from `rand`: { name, size }, or null (water, peaks). */
function herdAt (vanilla, rand, x, z) {
  const mobs = BIOMES[vanilla.biomeAt(x, z)].mobs
  if (mobs.length === 0) return null
  const [name, , smallest, largest] = weighted(rand, mobs.map((mob) => [mob, mob[1]]))
  return { name, size: Math.min(HERD_SIZE, between(rand, smallest, largest)) }
}

/**
 * The herd of chunk (chunkX, chunkZ) of world `seed`, the same whenever asked: null for nine
 * chunks in ten, else { name, size, x, z, rand } centred at (x, z), two blocks in from the
 * chunk's edges so that the herd (two blocks either way) stays in it; `rand` goes on to place
 * its animals.
 */
function chunkHerd (vanilla, seed, chunkX, chunkZ) {
  const rand = stream(seed, 'chunk herd', chunkX, chunkZ)
  if (rand() >= CHUNK_HERD_CHANCE) return null
  const x = chunkX * 16 + 2 + Math.floor(rand() * 12)
  const z = chunkZ * 16 + 2 + Math.floor(rand() * 12)
  const herd = herdAt(vanilla, rand, x, z)
  return herd && { ...herd, x, z, rand }
}

module.exports = { herdAt, chunkHerd, HERD_SIZE, CHUNK_HERD_CHANCE }
