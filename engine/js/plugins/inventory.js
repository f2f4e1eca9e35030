// `bot.inventory`: the player's inventory window, slots numbered as in Mineflayer
// (0 crafting output, 1-4 crafting grid, 5-8 armour, 9-35 main, 36-44 hotbar, 45 off-hand).
export function inject(bot, ops) {
  const items = () => ops.op_odyssey_inventory();
  bot.inventory = {
    /** Items in the main inventory and hotbar. */
    items() {
      return items().filter((item) => item.slot >= 9 && item.slot <= 44);
    },
    /** How many of an item (by name or item id) the inventory holds. */
    count(nameOrId) {
      return items()
        .filter((item) => item.slot >= 9 && item.slot <= 45 && matches(item, nameOrId))
        .reduce((total, item) => total + item.count, 0);
    },
  };
}

function matches(item, nameOrId) {
  return typeof nameOrId === "number" ? item.type === nameOrId : item.name === nameOrId;
}
