#!/usr/bin/env node
// Regenerates registry-26.1.json: the item, block, food, entity and recipe facts of
// Minecraft 26.1 that odyssey needs, taken from minecraft-data (the version pinned by the test
// server). Run from the repository root after `npm ci` in tests/server:
//   node protocol/data/generate-registry.js
'use strict'

const fs = require('fs')
const path = require('path')

const VERSION = '26.1'
const serverModules = path.join(__dirname, '..', '..', 'tests', 'server', 'node_modules')
const minecraftData = require(path.join(serverModules, 'minecraft-data'))
const data = minecraftData(VERSION)
if (!data) throw new Error(`minecraft-data has no data for ${VERSION}`)

// Names that older skill libraries use for things 26.1 calls otherwise.
const ITEM_ALIASES = {
  leather_cap: 'leather_helmet',
  leather_tunic: 'leather_chestplate',
  leather_pants: 'leather_leggings',
  lapis_lazuli_ore: 'lapis_ore',
  deepslate_lapis_lazuli_ore: 'deepslate_lapis_ore',
  grass: 'short_grass',
  wooden_planks: 'oak_planks',
  log: 'oak_log',
  scute: 'turtle_scute'
}

const pick = (object, keys) =>
  Object.fromEntries(keys.filter((key) => object[key] !== undefined).map((key) => [key, object[key]]))

const items = data.itemsArray.map((item) =>
  pick(item, ['id', 'name', 'displayName', 'stackSize', 'maxDurability']))

const blocks = data.blocksArray.map((block) => ({
  ...pick(block, ['id', 'name', 'displayName', 'hardness', 'resistance', 'diggable', 'material',
    'transparent', 'emitLight', 'boundingBox', 'defaultState', 'minStateId', 'maxStateId', 'drops']),
  harvestTools: block.harvestTools ? Object.keys(block.harvestTools).map(Number) : undefined,
  states: block.states?.map((state) => pick(state, ['name', 'type', 'num_values', 'values']))
}))

const foods = data.foodsArray.map((food) => pick(food, ['id', 'name', 'foodPoints', 'saturation']))

const entities = data.entitiesArray.map((entity) =>
  pick(entity, ['id', 'name', 'displayName', 'type', 'category', 'width', 'height']))

// Recipes keyed by result item id, each shaped (`inShape`, rows of item ids or null) or
// shapeless (`ingredients`), with its `result {id, count}`.
const recipes = Object.fromEntries(Object.entries(data.recipes).map(([id, list]) => [
  id,
  list.map((recipe) => pick(recipe, ['inShape', 'ingredients', 'result']))
]))

const aliases = Object.fromEntries(Object.entries(ITEM_ALIASES)
  .filter(([, name]) => data.itemsByName[name] || data.blocksByName[name]))

const registry = {
  version: VERSION,
  dataVersion: data.version.dataVersion,
  protocolVersion: data.version.version,
  source: `minecraft-data ${require(path.join(serverModules, 'minecraft-data', 'package.json')).version}`,
  items,
  blocks,
  foods,
  entities,
  recipes,
  aliases
}

const out = path.join(__dirname, `registry-${VERSION}.json`)
fs.writeFileSync(out, JSON.stringify(registry) + '\n')
console.log(`wrote ${out}: ${items.length} items, ${blocks.length} blocks, ` +
  `${Object.keys(recipes).length} craftable items, ${Object.keys(aliases).length} aliases`)
