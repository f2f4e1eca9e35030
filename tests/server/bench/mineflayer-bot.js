#!/usr/bin/env node
// One Mineflayer bot, connected and idle, for `odyssey bench` to compare memory with: prints
// `spawned` once in the world and stays until its standard input closes.
// Usage: node bench/mineflayer-bot.js HOST:PORT USERNAME
'use strict'

const mineflayer = require('mineflayer')

const [address, username = 'mineflayer'] = process.argv.slice(2)
const [host, port] = (address ?? '').split(':')
if (!host || !port) {
  console.error('usage: node bench/mineflayer-bot.js HOST:PORT [USERNAME]')
  process.exit(2)
}
const bot = mineflayer.createBot({ host, port: Number(port), username, version: '26.1', auth: 'offline' })
bot.once('spawn', () => console.log('spawned'))
bot.on('error', (err) => { console.error('mineflayer:', err.message); process.exit(1) })
bot.on('kicked', (reason) => { console.error('kicked:', reason); process.exit(1) })
process.stdin.on('end', () => process.exit(0))
process.stdin.resume()
