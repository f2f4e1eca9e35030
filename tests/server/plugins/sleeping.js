// Beds as vanilla has them, as far as odyssey's skills need. Right-clicking a bed from time
// 12542 to 23459 lays the player in it: its pose becomes sleeping and its sleeping position the
// bed (entity metadata 6 and 14), for itself and the players around. Once every player online
// has slept 100 ticks, the night is skipped (time 0) and everyone gets up; getting up earlier
// is the player command `stop_sleeping`. Outside those hours the player is told it can sleep only at
// night. Monsters nearby, bed explosions in other dimensions and respawn points are not emulated.
'use strict'

const NIGHT = [12542, 23459]
const SLEEP_TICKS = 100
const POSE = 6
const SLEEPING_POS = 14
const STANDING = 0
const SLEEPING = 2

module.exports.server = function (serv) {
  const { registry } = serv

  function lieDown (player, position) {
    player.sleepingSince = Date.now()
    announce(player, [
      { key: POSE, type: 'pose', value: SLEEPING },
      { key: SLEEPING_POS, type: 'optional_block_pos', value: position }
    ])
    setTimeout(skipNightIfAllSleep, SLEEP_TICKS * 50 + 50)
  }

  function getUp (player) {
    if (!player.sleepingSince) return
    player.sleepingSince = null
    announce(player, [
      { key: POSE, type: 'pose', value: STANDING },
      { key: SLEEPING_POS, type: 'optional_block_pos', value: undefined }
    ])
  }

  function announce (player, metadata) {
    player._client.write('entity_metadata', { entityId: player.id, metadata })
    player._writeOthersNearby('entity_metadata', { entityId: player.id, metadata })
  }

  function skipNightIfAllSleep () {
    const rested = (player) => player.sleepingSince && Date.now() - player.sleepingSince >= SLEEP_TICKS * 50
    if (serv.players.length === 0 || !serv.players.every(rested)) return
    serv.setTime(0)
    serv.players.forEach(getUp)
  }

  serv.getUp = getUp
  serv.once('asap', () => {
    for (const bed of registry.blocksArray.filter((block) => block.name.endsWith('_bed'))) {
      serv.onBlockInteraction(bed.name, ({ player, block }) => {
        if (player.crouching && player.inventory.slots[36 + player.heldItemSlot]) return false
        if (serv.time < NIGHT[0] || serv.time > NIGHT[1]) {
          player.chat('You can sleep only at night')
        } else if (!player.sleepingSince) {
          lieDown(player, block.position)
        }
        return true
      })
    }
  })
}

module.exports.player = function (player, serv) {
  player._client.on('entity_action', ({ actionId }) => {
    if (actionId === 'stop_sleeping') serv.getUp(player)
  })
}
