// `bot.equip` / `bot.unequip`: hand, off-hand and the four armour slots.
const DESTINATIONS = ["hand", "off-hand", "head", "torso", "legs", "feet"];
const ARMOUR_SLOTS = { head: 5, torso: 6, legs: 7, feet: 8, "off-hand": 45 };

function checkDestination(destination) {
  if (!DESTINATIONS.includes(destination)) {
    throw new TypeError(`equip: destination must be one of ${DESTINATIONS.join(", ")}, got ${destination}`);
  }
}

export function inject(bot, ops) {
  /** Accepts an Item (as inventory methods return), an item id or an item name. */
  bot.equip = async (item, destination = "hand") => {
    checkDestination(destination);
    const stack = typeof item === "object" && item !== null && typeof item.slot === "number"
      ? bot.inventory.slots[item.slot]
      : bot.inventory.findInventoryItem(item);
    if (!stack) {
      const name = typeof item === "object" && item !== null ? item.name : item;
      throw new Error(`cannot equip ${name}: none in the inventory`);
    }
    await ops.op_odyssey_equip(stack.slot, destination);
  };

  bot.unequip = async (destination) => {
    checkDestination(destination);
    await ops.op_odyssey_unequip(destination);
  };

  bot.getEquipmentDestSlot = (destination) => {
    checkDestination(destination);
    return destination === "hand" ? 36 + bot.quickBarSlot : ARMOUR_SLOTS[destination];
  };
}
