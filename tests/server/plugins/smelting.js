// Furnaces as vanilla runs them, which flying-squid lacks: fuel burns for its vanilla time,
// each item takes 200 ticks (10 s) to smelt, and the window shows fuel and progress through
// the furnace's data properties. The smelting and fuel tables below are vanilla's facts for
// the items odyssey's skills smelt; minecraft-data has no smelting data.
'use strict'

const COOK_TICKS = 200

const SMELTS = {
  raw_iron: 'iron_ingot', iron_ore: 'iron_ingot', deepslate_iron_ore: 'iron_ingot',
  raw_gold: 'gold_ingot', gold_ore: 'gold_ingot', deepslate_gold_ore: 'gold_ingot',
  raw_copper: 'copper_ingot', copper_ore: 'copper_ingot', deepslate_copper_ore: 'copper_ingot',
  sand: 'glass', red_sand: 'glass', cobblestone: 'stone', stone: 'smooth_stone', clay_ball: 'brick',
  cactus: 'green_dye', beef: 'cooked_beef', porkchop: 'cooked_porkchop', chicken: 'cooked_chicken',
  mutton: 'cooked_mutton', rabbit: 'cooked_rabbit', cod: 'cooked_cod', salmon: 'cooked_salmon',
  potato: 'baked_potato', kelp: 'dried_kelp', oak_log: 'charcoal', birch_log: 'charcoal',
  spruce_log: 'charcoal', jungle_log: 'charcoal', acacia_log: 'charcoal', dark_oak_log: 'charcoal',
  netherrack: 'nether_brick', wet_sponge: 'sponge', ancient_debris: 'netherite_scrap'
}

// Burn time in ticks.
const FUELS = {
  coal: 1600, charcoal: 1600, coal_block: 16000, lava_bucket: 20000, blaze_rod: 2400,
  stick: 100, bamboo: 50, crafting_table: 300, chest: 300, dried_kelp_block: 4001
}
const fuelTicks = (name) => FUELS[name] ?? (/_(log|planks|wood)$/.test(name) ? 300 : /^wooden_/.test(name) ? 200 : 0)

module.exports.server = function (serv) {
  const { registry } = serv
  const Item = require('prismarine-item')(registry)
  serv.furnaces = new Map()

  /** The furnace at a position: three slots (input, fuel, output) and its fire. */
  serv.furnaceAt = (position) => {
    const key = position.toString()
    if (!serv.furnaces.has(key)) {
      serv.furnaces.set(key, { slots: [null, null, null], burnLeft: 0, burnTotal: 0, cook: 0, viewers: new Set() })
    }
    return serv.furnaces.get(key)
  }

  serv.on('tick', () => {
    for (const furnace of serv.furnaces.values()) {
      if (step(furnace)) for (const notify of furnace.viewers) notify()
    }
  })

  /** Advances one tick; true when anything a viewer sees changed. */
  function step (furnace) {
    const [input, fuel, output] = furnace.slots
    const resultName = input && SMELTS[registry.items[input.type]?.name]
    const result = resultName && registry.itemsByName[resultName]
    const fits = result && (!output || (output.type === result.id && output.count < output.stackSize))
    let changed = false
    if (furnace.burnLeft > 0) {
      furnace.burnLeft--
      changed = true
    }
    if (fits && furnace.burnLeft === 0 && fuel && fuelTicks(registry.items[fuel.type]?.name) > 0) {
      furnace.burnLeft = furnace.burnTotal = fuelTicks(registry.items[fuel.type].name)
      furnace.slots[1] = fuel.count > 1 ? new Item(fuel.type, fuel.count - 1) : null
      changed = true
    }
    if (fits && furnace.burnLeft > 0) {
      furnace.cook++
      if (furnace.cook >= COOK_TICKS) {
        furnace.cook = 0
        furnace.slots[0] = input.count > 1 ? new Item(input.type, input.count - 1) : null
        furnace.slots[2] = new Item(result.id, (output?.count ?? 0) + 1)
      }
      changed = true
    } else if (furnace.cook > 0) {
      furnace.cook = 0
      changed = true
    }
    return changed
  }
}

/** The furnace data properties a client reads: fuel left and its total, cook progress and its total. */
module.exports.properties = (furnace) => [furnace.burnLeft, furnace.burnTotal, furnace.cook, COOK_TICKS]
