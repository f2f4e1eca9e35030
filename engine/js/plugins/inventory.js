// `bot.inventory`: the player's inventory window, slots numbered as in Mineflayer
// (0 crafting output, 1-4 crafting grid, 5-8 armour, 9-35 main, 36-44 hotbar, 45 off-hand).
const WINDOW_SLOTS = 46;
const STORAGE = [9, 44];

export function inject(bot, ops, { items: { itemIdOf, toItem } }) {
  const items = () => ops.op_odyssey_inventory().map(toItem);
  // An unknown name throws, naming the closest item: a typo is not "none in the inventory".
  const itemId = (nameOrId) => itemIdOf(ops, nameOrId);
  const inStorage = (item) => item.slot >= STORAGE[0] && item.slot <= STORAGE[1];

  bot.inventory = {
    /** All 46 slots of the player window; empty ones are null. */
    get slots() {
      const slots = new Array(WINDOW_SLOTS).fill(null);
      for (const item of items()) slots[item.slot] = item;
      return slots;
    },
    /** Items in the main inventory and hotbar. */
    items() {
      return items().filter(inStorage);
    },
    /** How many of an item (by name or item id) the inventory holds, off-hand included. */
    count(nameOrId) {
      const id = itemId(nameOrId);
      return items()
        .filter((item) => item.slot >= STORAGE[0] && item.slot <= 45 && item.type === id)
        .reduce((total, item) => total + item.count, 0);
    },
    /** The first stack of an item (by id or name) in the main inventory and hotbar, or null. */
    findInventoryItem(nameOrId, _metadata = null, notFull = false) {
      const id = itemId(nameOrId);
      return items().find((item) => inStorage(item) && item.type === id && (!notFull || item.count < item.stackSize)) ?? null;
    },
    emptySlotCount() {
      return STORAGE[1] - STORAGE[0] + 1 - items().filter(inStorage).length;
    },
  };
  Object.defineProperty(bot, "heldItem", {
    get: () => bot.inventory.slots[36 + bot.quickBarSlot],
    enumerable: true,
  });
}
