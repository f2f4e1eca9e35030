// Hunger and eating as vanilla has them, as far as odyssey's tests need: using a food item
// eats it after 32 ticks (1.6 s) when the player is hungry, restoring minecraft-data's food
// points and saturation. Adds `/food <0-20>` (test server only) to make a player hungry, and
// starts players with vanilla's 5 saturation (flying-squid leaves it unset: NaN).
'use strict'

const EAT_TICKS = 32
const ALWAYS_EDIBLE = new Set(['golden_apple', 'enchanted_golden_apple', 'chorus_fruit'])

module.exports.server = function (serv) {
  serv.once('asap', () => {
    serv.commands.add({
      base: 'food',
      info: 'set your food level (test server only)',
      usage: '/food <0-20>',
      op: true,
      onlyPlayer: true,
      parse: (args) => /^\d+$/.test(args.trim()) && Math.min(20, Number(args.trim())),
      action (food, ctx) {
        ctx.player.updateFood(food)
      }
    })
  })
}

module.exports.player = function (player, serv) {
  const { registry } = serv
  player.once('spawned', () => {
    if (!Number.isFinite(player.foodSaturation)) player.updateFoodSaturation(5)
  })

  player._client.on('use_item', ({ hand }) => {
    const slot = hand === 'off_hand' ? 45 : 36 + player.heldItemSlot
    const item = player.inventory.slots[slot]
    const food = item && registry.foods[item.type]
    if (!food || (player.food >= 20 && !ALWAYS_EDIBLE.has(food.name))) return
    clearTimeout(player.eating)
    player.eating = setTimeout(() => {
      const now = player.inventory.slots[slot]
      if (!now || now.type !== item.type) return
      now.count -= 1
      player.inventory.updateSlot(slot, now.count > 0 ? now : null)
      player.food = Math.min(20, player.food + food.foodPoints)
      player.updateFoodSaturation(Math.min(player.food, (player.foodSaturation || 0) + food.saturation))
    }, EAT_TICKS * 50)
  })
}
