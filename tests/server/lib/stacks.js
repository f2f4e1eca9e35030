// Item stacks in a player's windows, shared by the plugins that hand items out or take them:
// copying, storing as vanilla does (topping up stacks first, then the first empty slot), the
// held stack.
'use strict'

const HOTBAR = [36, 44]
const MAIN = [9, 35]

module.exports = function stacks (registry) {
  const Item = require('prismarine-item')(registry)

  function copy (item, slot) {
    if (!item) return null
    const result = new Item(item.type, item.count, item.metadata, item.nbt)
    if (slot !== undefined) result.slot = slot
    return result
  }

  /** Puts a stack into the first slots of `first`..`last` with room; false when it does not fit. */
  function store (window, item, first, last) {
    for (let slot = first; slot <= last && item.count > 0; slot++) {
      const there = window.slots[slot]
      if (there && there.type === item.type && there.count < there.stackSize) {
        const moved = Math.min(item.count, there.stackSize - there.count)
        window.updateSlot(slot, copy({ ...there, count: there.count + moved }, slot))
        item.count -= moved
      }
    }
    for (let slot = first; slot <= last && item.count > 0; slot++) {
      if (!window.slots[slot]) {
        window.updateSlot(slot, copy(item, slot))
        item.count = 0
      }
    }
    return item.count === 0
  }

  /** Gives `count` of the item `name` to the player: hotbar first, as vanilla's pickup does. */
  function give (player, name, count = 1) {
    const item = new Item(registry.itemsByName[name].id, count)
    return store(player.inventory, item, HOTBAR[0], HOTBAR[1]) || store(player.inventory, item, MAIN[0], MAIN[1])
  }

  const heldSlot = (player, hand = 'main_hand') => hand === 'off_hand' ? 45 : 36 + player.heldItemSlot

  /** The stack in the player's hand, with its item name, or null. */
  function held (player, hand) {
    const item = player.inventory.slots[heldSlot(player, hand)]
    return item ? Object.assign(item, { name: registry.items[item.type].name }) : null
  }

  /** Uses up `count` of the held stack; a survival player only. */
  function useHeld (player, hand, count = 1) {
    if (player.gameMode === 1) return
    const slot = heldSlot(player, hand)
    const item = player.inventory.slots[slot]
    if (!item) return
    player.inventory.updateSlot(slot, item.count > count ? copy({ ...item, count: item.count - count }, slot) : null)
  }

  /** Swaps one of the held item for `name` (a bucket for a filled one): in the hand when it was the last. */
  function exchangeHeld (player, hand, name) {
    const slot = heldSlot(player, hand)
    const item = player.inventory.slots[slot]
    if (item && item.count === 1 && player.gameMode !== 1) {
      player.inventory.updateSlot(slot, new Item(registry.itemsByName[name].id, 1))
      return
    }
    useHeld(player, hand)
    give(player, name)
  }

  return { Item, copy, store, give, held, useHeld, exchangeHeld }
}
