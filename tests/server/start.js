#!/usr/bin/env node
// odyssey's test server: flying-squid serving Minecraft 26.1 offline on 127.0.0.1.
// Usage: node start.js [--port N] [--version 26.1] [--world flat|generated|vanilla] [--seed N]
// `flat` (the default) is flying-squid's superflat grass; `generated` is lib/world-generator.js:
// trees, ponds, stone and ores at depth, the same world for the same seed; `vanilla` is
// lib/vanilla-generator.js: vanilla's terrain from y -64 to 319 (oceans, rivers, hills,
// mountains, biomes, caves, ores at vanilla's heights), the same world for the same seed.
// Prints exactly one line starting with READY_LINE once clients can connect (it names the port
// and the world's temporary folder); exits when its standard input closes, so a test that dies
// never leaves a server behind, and removes that folder as it goes.
'use strict'

const fs = require('fs')
const os = require('os')
const path = require('path')
const { liftVersionCheck, registerChunkCodec, cacheFluidLookups } = require('./lib/compat')

const READY_LINE = 'odyssey-test-server ready'

// flying-squid's `generation` setting for each --world. The vanilla generator also gets the seed
// as `worldSeed`: flying-squid replaces a seed of 0 with a random one.
const WORLDS = {
  flat: () => ({ name: 'superflat', options: {} }),
  generated: (seed) => ({ name: path.join(__dirname, 'lib', 'world-generator.js'), options: { seed } }),
  vanilla: (seed) => ({ name: path.join(__dirname, 'lib', 'vanilla-generator.js'), options: { seed, worldSeed: seed } })
}

function parseArgs (argv) {
  const args = { port: 25565, version: '26.1', world: 'flat', seed: 1 }
  for (let i = 0; i < argv.length; i++) {
    const flag = argv[i]
    const value = argv[i + 1]
    if (flag === '--port') { args.port = Number(value); i++ } else if (flag === '--version') { args.version = value; i++ } else if (flag === '--world') { args.world = value; i++ } else if (flag === '--seed') { args.seed = Number(value); i++ } else {
      throw new Error(`unknown argument '${flag}' (expected --port N, --version V, --world flat|generated|vanilla or --seed N)`)
    }
  }
  if (!Object.keys(WORLDS).includes(args.world)) {
    throw new Error(`--world must be flat, generated or vanilla, got '${args.world}'`)
  }
  if (!Number.isInteger(args.seed)) {
    throw new Error(`--seed must be an integer, got '${argv[argv.indexOf('--seed') + 1]}'`)
  }
  if (!Number.isInteger(args.port) || args.port < 0 || args.port > 65535) {
    throw new Error(`--port must be an integer from 0 to 65535, got '${argv[argv.indexOf('--port') + 1]}'`)
  }
  return args
}

function main () {
  const args = parseArgs(process.argv.slice(2))
  liftVersionCheck(args.version)
  registerChunkCodec(args.version)
  cacheFluidLookups()
  const { createMCServer } = require('flying-squid')

  // A fresh world folder per start: flying-squid otherwise keeps players' positions and
  // inventories between runs.
  const worldFolder = fs.mkdtempSync(path.join(os.tmpdir(), 'odyssey-world-'))
  const removeWorld = () => fs.rmSync(worldFolder, { recursive: true, force: true })

  const server = createMCServer({
    'online-mode': false,
    host: '127.0.0.1',
    port: args.port,
    version: args.version,
    motd: 'odyssey test server',
    'max-players': 120,
    gameMode: 0,
    // Peaceful: hostile mobs fight back only above it (plugins/hostile.js).
    difficulty: 0,
    generation: WORLDS[args.world](args.seed),
    'everybody-op': true,
    'view-distance': 4,
    'max-entities': 200,
    kickTimeout: 30000,
    modpe: false,
    'player-list-text': { header: { text: 'odyssey' }, footer: { text: 'test server' } },
    worldFolder,
    logging: false,
    plugins: {
      [path.join(__dirname, 'plugins', 'protocol-fixes.js')]: {},
      [path.join(__dirname, 'plugins', 'digging.js')]: {},
      [path.join(__dirname, 'plugins', 'food.js')]: {},
      [path.join(__dirname, 'plugins', 'mobs.js')]: {},
      [path.join(__dirname, 'plugins', 'animals.js')]: {},
      [path.join(__dirname, 'plugins', 'farming.js')]: {},
      [path.join(__dirname, 'plugins', 'fishing.js')]: {},
      [path.join(__dirname, 'plugins', 'archery.js')]: {},
      [path.join(__dirname, 'plugins', 'sleeping.js')]: {},
      [path.join(__dirname, 'plugins', 'smelting.js')]: {},
      [path.join(__dirname, 'plugins', 'windows.js')]: {},
      [path.join(__dirname, 'plugins', 'commands.js')]: {},
      [path.join(__dirname, 'plugins', 'unlocks.js')]: {},
      [path.join(__dirname, 'plugins', 'hostile.js')]: {},
      [path.join(__dirname, 'plugins', 'spawn.js')]: {}
    }
  })

  let stopping = false
  const stop = (code) => {
    if (stopping) return
    stopping = true
    removeWorld()
    process.exit(code)
  }
  server.on('error', (err) => { console.error('server error:', err); stop(1) })
  server.on('listening', (port) => {
    // Plugins may have more to do before players come (the generated and vanilla worlds' herds).
    server.waitForReady(10000).then(() => Promise.all(server.readyTasks ?? [])).then(() => {
      console.log(`${READY_LINE} port=${port} version=${args.version} world=${worldFolder}`)
    }, (err) => { console.error('server never became ready:', err); stop(1) })
  })
  process.stdin.on('end', () => stop(0))
  process.stdin.on('error', () => stop(0))
  process.stdin.resume()
  process.on('SIGTERM', () => stop(0))
  process.on('SIGINT', () => stop(0))
}

try {
  main()
} catch (err) {
  console.error(`odyssey-test-server: ${err.message}`)
  process.exit(2)
}
