// Rewrites what flying-squid 1.12 sends so that a strict, vanilla-like client (azalea)
// accepts it: flying-squid writes some packets in pre-1.21.2 shapes that minecraft-protocol
// then serialises into bytes a 26.1 client cannot parse.
'use strict'

const SOUND_PACKETS = new Set(['sound_effect', 'entity_sound_effect'])
const ENTITY_RESEND_MS = 1000
// 26.1 heightmaps pack 256 nine-bit entries (world height 384) into 37 longs.
const HEIGHTMAP_LONGS = 37

function rewritePacket (serv, name, params) {
  if (SOUND_PACKETS.has(name)) return null // malformed for 1.21+: clients fail to parse them
  switch (name) {
    case 'spawn_entity': {
      const entity = serv.entities[params.entityId]
      if (entity?.type === 'player' && !params.type) {
        return { ...params, type: serv.registry.entitiesByName.player.id }
      }
      return params
    }
    case 'entity_teleport':
      if ('flags' in params) return params
      return {
        entityId: params.entityId,
        x: params.x,
        y: params.y,
        z: params.z,
        dx: 0,
        dy: 0,
        dz: 0,
        yaw: params.yaw,
        pitch: params.pitch,
        flags: {},
        onGround: params.onGround
      }
    case 'map_chunk':
      if (Array.isArray(params.heightmaps)) return params
      return {
        ...params,
        heightmaps: [{ type: 'motion_blocking', data: new Array(HEIGHTMAP_LONGS).fill([0, 0]) }]
      }
    case 'spawn_position':
      if ('globalPos' in params) return params
      return {
        globalPos: { dimensionName: 'minecraft:overworld', location: params.location },
        yaw: 0,
        pitch: 0
      }
    case 'update_time': {
      if ('clockUpdates' in params) return params
      // flying-squid sends the time of day as an i64 pair; 26.1 sends each world clock's
      // ticks, and the overworld's clock is the first of the world_clock registry.
      // flying-squid leaves the world's age at 0; its tick counter is that age.
      const timeOfDay = Array.isArray(params.time) ? params.time[1] : Number(params.time ?? 0)
      return {
        age: [0, serv.tickCount ?? 0],
        clockUpdates: [{ id: 0, totalTicks: timeOfDay, partialTick: 0, rate: 1 }]
      }
    }
    default:
      return params
  }
}

const GAME_MODES = ['survival', 'creative', 'adventure', 'spectator']

module.exports.server = function (serv, settings) {
  serv.viewDistance = settings['view-distance']
  serv._server.on('connection', (client) => {
    const write = client.write.bind(client)
    client.write = (name, params) => {
      const rewritten = rewritePacket(serv, name, params)
      if (rewritten !== null) write(name, rewritten)
    }
  })
}

module.exports.player = function (player, serv) {
  // flying-squid learns the client's view distance from the play-state settings packet, which
  // 26.1 clients send during configuration instead; without it no chunk beyond the first
  // seven by seven around the spawn is ever sent. Use the server's view distance.
  player.view = player.view ?? serv.viewDistance
  // flying-squid tells only the other players about a finished dig; the digger's client
  // then rolls the block back when the dig is acknowledged, so tell the digger too.
  const changeBlock = player.changeBlock
  player.changeBlock = async (position, blockType, blockData) => {
    await changeBlock(position, blockType, blockData)
    player.sendBlock(position, await player.world.getBlockStateId(position))
  }
  // flying-squid sends the login position again once the client first sends a look or an
  // on-ground-only packet, against falls through a world still loading. A 26.1 client may send
  // neither for a long time (azalea looks only when a skill does), and then the bot, by now
  // somewhere else, is pulled back to where it logged in. The client has its chunks when it
  // spawns: send the position again at once. ('asap': after flying-squid's own player
  // plugins, which load after this one and define waitPlayerLogin.)
  player.once('asap', () => { player.waitPlayerLogin = () => Promise.resolve() })
  // A 26.1 client keeps only the chunks around the centre the server last named
  // (set_chunk_cache_center, `update_view_position` here). flying-squid names one when a
  // walking player crosses into another chunk, but not at login nor on a teleport: a player
  // that logs in or is teleported far from the world's spawn dropped every chunk it was sent
  // (azalea: "not in the render distance"). Name it with every position the server sends.
  let centre = null
  const sendCentre = () => {
    const chunkX = Math.floor(player.position.x / 16)
    const chunkZ = Math.floor(player.position.z / 16)
    if (centre && centre.chunkX === chunkX && centre.chunkZ === chunkZ) return
    centre = { chunkX, chunkZ }
    player._client.write('update_view_position', centre)
  }
  player.once('asap', () => {
    const sendSelfPosition = player.sendSelfPosition
    player.sendSelfPosition = (...args) => {
      if (args[0]) player.position = args[0]
      sendCentre()
      return sendSelfPosition.apply(player, args)
    }
  })
  player.on('move', sendCentre)
  // 26.1's client_command names its action ('perform_respawn') where flying-squid compares it
  // with 0, and its respawn packet carries the world as one `worldState` (flying-squid writes
  // the old flat fields, which fail to serialise): a dead player never came back. Respawn as
  // flying-squid means to: where it died (not at the world spawn), with full health and food,
  // keeping its inventory.
  player.once('asap', () => {
    player._sendRespawn = () => player._client.write('respawn', {
      worldState: { ...serv.registry.loginPacket.worldState, gamemode: GAME_MODES[player.gameMode] ?? 'survival' },
      copyMetadata: 0
    })
  })
  player._client.on('client_command', ({ actionId }) => {
    if (actionId !== 'perform_respawn' || player.health > 0) return
    player.behavior('requestRespawn', {}, async () => {
      // The client forgets its chunks on a respawn: send them again.
      player._unloadAllChunks()
      player._sendRespawn()
      player.updateHealth(20)
      player.updateFood(20)
      player.nearbyEntities = []
      player.updateAndSpawn()
      await player.worldSendInitialChunks()
      player.sendSelfPosition()
      player.worldSendRestOfChunks()
    })
  })
  // The entities around a joining player go out with its first chunks, and a client still
  // settling into the world (azalea, on a loaded machine) can lose them all; flying-squid never
  // sends them again. Send them once more when the client has had a second to settle.
  player.once('spawned', () => setTimeout(() => {
    if (!player._client.ended) player.nearbyEntities.forEach((entity) => player.spawnEntity(entity))
  }, ENTITY_RESEND_MS))
}
