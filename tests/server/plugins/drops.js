// Tool-dependent drops as vanilla has them: a block that needs a tool to be harvested (stone
// and ores a pickaxe of a high enough tier, snow a shovel, ...: minecraft-data's `harvestTools`)
// drops nothing when dug with anything else. flying-squid drops every block's loot whatever
// the player holds.
'use strict'

module.exports.player = function (player, serv) {
  const { registry } = serv
  // flying-squid's 'dug' behaviour hands its data to listeners before it drops the loot.
  player.on('dug', (data) => {
    const tools = registry.blocks[data.block.type]?.harvestTools
    const held = player.inventory.slots[36 + player.heldItemSlot]
    if (tools && !(held && tools[held.type])) data.dropBlock = false
  })
}
