// Start-up patches that let flying-squid 1.12 run a Minecraft version newer than it lists
// as tested: its libraries (minecraft-protocol, minecraft-data) know the version already.
'use strict'

const path = require('path')

/** flying-squid refuses versions above its tested list; raise the ceiling before it loads. */
function liftVersionCheck (version) {
  const versionInfo = require('flying-squid/src/lib/version')
  if (!versionInfo.testedVersions.includes(version)) versionInfo.testedVersions.push(version)
  versionInfo.latestSupportedVersion = version
}

/**
 * prismarine-provider-anvil maps each major version to a chunk codec and has none for 26.x;
 * its 1.18+ codec reads and writes 26.1 chunks, so route unknown versions there.
 */
function registerChunkCodec (version) {
  const modulePath = require.resolve('prismarine-provider-anvil/src/chunk.js')
  const original = require(modulePath)
  const modernCodec = require(path.join(path.dirname(modulePath), '1.18', 'chunk.js'))
  const PrismarineChunk = require('prismarine-chunk')
  const patched = (registryOrVersion) => {
    const registry = typeof registryOrVersion === 'string' ? require('prismarine-registry')(registryOrVersion) : registryOrVersion
    if (registry.version.majorVersion === version || registry.version['>']('1.21.10')) {
      return modernCodec(PrismarineChunk(registry), registry)
    }
    return original(registry)
  }
  require.cache[modulePath].exports = patched
}

/**
 * 26.1 chunk sections count their fluid blocks, and prismarine-chunk finds out whether a state
 * is a fluid by building a whole Block (and its Biome) on every set: most of the test server's
 * time went there, generating the chunks a bot sees. The answer depends on the state alone, so
 * it is asked once per state; the section uses its Block for nothing else.
 */
function cacheFluidLookups () {
  const modulePath = require.resolve('prismarine-chunk/src/pc/common/PaletteChunkSection.js')
  const original = require(modulePath)
  require.cache[modulePath].exports = (Block) => {
    const known = new Map()
    const fromStateId = (stateId) => {
      let block = known.get(stateId)
      if (block === undefined) {
        const { name, isWaterlogged } = Block.fromStateId(stateId)
        block = { name, isWaterlogged }
        known.set(stateId, block)
      }
      return block
    }
    return original({ fromStateId })
  }
}

module.exports = { liftVersionCheck, registerChunkCodec, cacheFluidLookups }
