// `bot.inventory`: the player's inventory window, slots numbered as in Mineflayer
// (0 crafting output, 1-4 crafting grid, 5-8 armour, 9-35 main, 36-44 hotbar, 45 off-hand).
export function inject(bot, ops) {
  const slots = () => ops.op_odyssey_inventory();
  // An unknown name throws, naming the closest item: a typo is not "none in the inventory".
  const itemId = (nameOrId) => typeof nameOrId === "number" ? nameOrId : ops.op_odyssey_item_id(String(nameOrId));
  bot.inventory = {
    /** Items in the main inventory and hotbar. */
    items() {
      return slots().filter((item) => item.slot >= 9 && item.slot <= 44);
    },
    /** How many of an item (by name or item id) the inventory holds, off-hand included. */
    count(nameOrId) {
      const id = itemId(nameOrId);
      return slots()
        .filter((item) => item.slot >= 9 && item.slot <= 45 && item.type === id)
        .reduce((total, item) => total + item.count, 0);
    },
  };
}
