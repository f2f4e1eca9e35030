// Windows as vanilla has them, which flying-squid lacks: crafting in the 2x2 grid of the
// player's inventory and the 3x3 grid of a crafting table, and chests that keep what is put
// in them. Clicking a grid recomputes the result slot from minecraft-data's recipes (shaped
// ones may be mirrored); taking the result uses up one of each ingredient; shift-clicking it
// crafts as many as fit. This plugin also makes the server apply inventory clicks at all:
// 26.1 clicks carry no item, which flying-squid's window code needs, so the item is filled in
// from the server's own slots.
'use strict'

const { properties } = require('./smelting')

// Menu ids of 26.1's menu registry.
const CRAFTING_TABLE_MENU = 12
const CHEST_MENU = 2 // minecraft:generic_9x3
const FURNACE_MENU = 14
const TABLE_GRID = [1, 9]
const INVENTORY_GRID = [1, 4]
const CHEST_SLOTS = 27

module.exports.server = function (serv) {
  const recipes = Object.values(serv.registry.recipes).flat()
  serv.matchRecipe = (cells, width) => matchRecipe(recipes, cells, width)
  // Block interactions exist once flying-squid's own plugins have loaded.
  // What each chest holds, by position, for as long as the server runs.
  serv.chestContents = new Map()
  serv.once('asap', () => {
    serv.onBlockInteraction('crafting_table', ({ player }) => {
      if (player.crouching) return false
      player.openCraftingTable()
      return true
    })
    serv.onBlockInteraction('furnace', ({ player, block }) => {
      if (player.crouching) return false
      player.openFurnace(block.position)
      return true
    })
    // Replaces flying-squid's handler, which opens an empty window and keeps nothing.
    serv.onBlockInteraction('chest', ({ player, block }) => {
      if (player.crouching) return false
      player.openChest(block.position)
      return true
    })
  })
}

module.exports.player = function (player, serv) {
  // External plugins are injected before flying-squid's inventory plugin has made the
  // player's inventory; 'asap' comes once every plugin is in.
  player.once('asap', () => injectCrafting(player, serv))
}

function injectCrafting (player, serv) {
  const { registry } = serv
  const { Item, copy, store } = require('../lib/stacks')(registry)
  const windows = require('prismarine-windows')(registry)
  const inventory = player.inventory
  const acceptInInventory = inventory.acceptClick.bind(inventory)

  // Open windows by id: the inventory (0) and at most one container.
  const openWindows = new Map()
  openWindows.set(0, craftingGrid({ window: inventory, grid: INVENTORY_GRID, width: 2, storage: [9, 44], accept: acceptInInventory }))

  // flying-squid hands every click, whatever its window, to the player's inventory...
  inventory.acceptClick = (click) => {
    const grid = openWindows.get(click.windowId)
    if (grid) grid.click(click)
  }
  // ...except shift-clicks and number keys, which it drops: apply those too.
  player._client.on('window_click', (click) => {
    if (click.mode === 1 || click.mode === 2) inventory.acceptClick(click)
  })

  /** Opens a window of `type`; its last 36 slots show the player's slots 9-44. */
  function openWindow (type, menu, title) {
    closeWindows()
    player.windowId = (player.windowId ?? 0) % 100 + 1
    const window = windows.createWindow(player.windowId, type, title)
    mirrorInventory(window, 'in')
    window.selectedItem = inventory.selectedItem
    player._client.write('open_window', {
      windowId: player.windowId,
      inventoryType: menu,
      windowTitle: serv._createChatComponent({ translate: title }).toNetworkFormat()
    })
    return window
  }

  player.openCraftingTable = () => {
    const table = openWindow('minecraft:crafting', CRAFTING_TABLE_MENU, 'container.crafting')
    const grid = craftingGrid({ window: table, grid: TABLE_GRID, width: 3, storage: [10, 45], accept: table.acceptClick.bind(table) })
    opened(table, grid, () => returnGridItems(table, TABLE_GRID))
  }

  player.openChest = (position) => {
    const key = position.toString()
    if (!serv.chestContents.has(key)) serv.chestContents.set(key, new Array(CHEST_SLOTS).fill(null))
    const contents = serv.chestContents.get(key)
    const chest = openWindow('minecraft:generic_9x3', CHEST_MENU, 'container.chest')
    contents.forEach((item, slot) => { chest.slots[slot] = copy(item, slot) })
    const handler = {
      click (click) {
        click.item = chest.slots[click.slot] ?? null
        chest.acceptClick(click)
        for (let slot = 0; slot < CHEST_SLOTS; slot++) contents[slot] = copy(chest.slots[slot])
      }
    }
    opened(chest, handler, () => {})
  }

  player.openFurnace = (position) => {
    const furnace = serv.furnaceAt(position)
    const window = openWindow('minecraft:furnace', FURNACE_MENU, 'container.furnace')
    const windowId = player.windowId
    const show = () => {
      furnace.slots.forEach((item, slot) => { window.slots[slot] = copy(item, slot) })
      sendWindow(window, windowId)
      properties(furnace).forEach((value, property) => {
        player._client.write('craft_progress_bar', { windowId, property, value })
      })
    }
    furnace.slots.forEach((item, slot) => { window.slots[slot] = copy(item, slot) })
    const handler = {
      click (click) {
        click.item = window.slots[click.slot] ?? null
        window.acceptClick(click)
        for (let slot = 0; slot < furnace.slots.length; slot++) furnace.slots[slot] = copy(window.slots[slot])
      }
    }
    furnace.viewers.add(show)
    opened(window, handler, () => furnace.viewers.delete(show))
    show()
  }

  /** Registers an open window: clicks go to `handler`, then the player's slots are synced. */
  function opened (window, handler, onClose) {
    const windowId = player.windowId
    openWindows.set(windowId, {
      window,
      onClose,
      click (click) {
        handler.click(click)
        mirrorInventory(window, 'out')
        sendWindow(window, windowId)
      }
    })
    sendWindow(window, windowId)
  }

  player._client.on('close_window', ({ windowId }) => {
    if (windowId === 0) returnGridItems(inventory, INVENTORY_GRID)
    else closeWindows(windowId)
  })

  function closeWindows (windowId) {
    for (const [id, open] of openWindows) {
      if (id === 0 || (windowId !== undefined && id !== windowId)) continue
      open.onClose()
      mirrorInventory(open.window, 'out')
      inventory.selectedItem = open.window.selectedItem
      openWindows.delete(id)
    }
  }

  /** A window's slots from `inventoryStart` on show the player's slots 9-44. */
  function mirrorInventory (window, direction) {
    const offset = window.inventoryStart - 9
    for (let slot = 9; slot <= 44; slot++) {
      if (direction === 'in') window.slots[slot + offset] = copy(inventory.slots[slot], slot + offset)
      else if (!sameStack(inventory.slots[slot], window.slots[slot + offset])) inventory.updateSlot(slot, copy(window.slots[slot + offset], slot))
    }
  }

  /** Closing a window gives back what is left in its grid, as vanilla does. */
  function returnGridItems (window, [first, last]) {
    for (let slot = first; slot <= last; slot++) {
      const item = window.slots[slot]
      if (!item) continue
      window.updateSlot(slot, null)
      store(inventory, copy(item), 9, 44)
    }
    window.updateSlot(0, null)
  }

  function craftingGrid ({ window, grid, width, storage, accept }) {
    const self = {
      click (click) {
        click.item = window.slots[click.slot] ?? null
        if (click.slot === 0) takeResult(click.mode)
        else accept(click)
        refreshResult()
      }
    }
    const cells = () => {
      const list = []
      for (let slot = grid[0]; slot <= grid[1]; slot++) list.push(window.slots[slot]?.type ?? null)
      return list
    }
    const refreshResult = () => {
      const result = serv.matchRecipe(cells(), width)
      const current = window.slots[0]
      if (!result) {
        if (current) window.updateSlot(0, null)
      } else if (!current || current.type !== result.id || current.count !== result.count) {
        window.updateSlot(0, new Item(result.id, result.count))
      }
    }
    const consume = () => {
      for (let slot = grid[0]; slot <= grid[1]; slot++) {
        const item = window.slots[slot]
        if (!item) continue
        if (item.count > 1) window.updateSlot(slot, copy({ ...item, count: item.count - 1 }, slot))
        else window.updateSlot(slot, null)
      }
    }
    const takeResult = (mode) => {
      if (mode === 1) { // shift-click: craft as many as fit into the inventory
        for (let result = window.slots[0]; result; result = window.slots[0]) {
          if (!store(window, copy(result), storage[0], storage[1])) break
          consume()
          refreshResult()
        }
        return
      }
      const result = window.slots[0]
      if (!result) return
      const cursor = window.selectedItem
      if (!cursor) window.selectedItem = copy(result)
      else if (cursor.type === result.type && cursor.count + result.count <= cursor.stackSize) cursor.count += result.count
      else return
      consume()
    }
    return self
  }

  function sameStack (a, b) {
    return (!a && !b) || (a && b && a.type === b.type && a.count === b.count)
  }

  function sendWindow (window, windowId) {
    player._client.write('window_items', {
      windowId,
      stateId: 0,
      items: window.slots.map((item) => Item.toNotch(item)),
      carriedItem: Item.toNotch(window.selectedItem)
    })
  }
}

/** The recipe result `{id, count}` for a grid of item ids (row-major, `width` wide), or null. */
function matchRecipe (recipes, cells, width) {
  const grid = trim(toRows(cells, width))
  const present = cells.filter((id) => id !== null).sort((a, b) => a - b)
  if (present.length === 0) return null
  for (const recipe of recipes) {
    if (recipe.inShape) {
      const shape = trim(recipe.inShape.map((row) => row.map((id) => id ?? null)))
      if (sameGrid(shape, grid) || sameGrid(shape.map((row) => [...row].reverse()), grid)) return recipe.result
    } else if (recipe.ingredients) {
      const needed = [...recipe.ingredients].sort((a, b) => a - b)
      if (needed.length === present.length && needed.every((id, i) => id === present[i])) return recipe.result
    }
  }
  return null
}

function toRows (cells, width) {
  const rows = []
  for (let i = 0; i < cells.length; i += width) rows.push(cells.slice(i, i + width))
  return rows
}

/** Drops empty outer rows and columns, and pads rows to one width. */
function trim (rows) {
  const width = Math.max(...rows.map((row) => row.length))
  const padded = rows.map((row) => [...row, ...new Array(width - row.length).fill(null)])
  const filledRows = padded.filter((row) => row.some((id) => id !== null))
  if (filledRows.length === 0) return []
  const first = padded.indexOf(filledRows[0])
  const last = padded.lastIndexOf(filledRows[filledRows.length - 1])
  const used = padded.slice(first, last + 1)
  const columns = [...Array(width).keys()].filter((c) => used.some((row) => row[c] !== null))
  return used.map((row) => row.slice(columns[0], columns[columns.length - 1] + 1))
}

function sameGrid (a, b) {
  return a.length === b.length && a.every((row, r) => row.length === b[r].length && row.every((id, c) => id === b[r][c]))
}

module.exports.matchRecipe = matchRecipe
