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

module.exports = { liftVersionCheck, registerChunkCodec }
