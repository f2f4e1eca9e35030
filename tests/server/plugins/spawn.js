// Where players appear. On the generated world (lib/world-generator.js) everyone spawns on the
// clear patch the generator keeps at its SPAWN point, standing on grass: flying-squid's own
// choice drops from y 81 onto whatever is below, a tree top included.
'use strict'

const generator = require('../lib/world-generator')

module.exports.server = function (serv, settings) {
  if (!String(settings.generation?.name ?? '').endsWith('world-generator.js')) return
  // flying-squid's settings plugin defines getSpawnPoint after external plugins have run.
  serv.once('pluginsReady', () => {
    serv.getSpawnPoint = async () => generator.SPAWN.clone()
  })
}
