// Container windows, as Mineflayer's: `bot.openContainer` / `bot.openChest` for storage,
// `bot.openFurnace` with its input, fuel and output slots.
const FURNACE = { input: 0, fuel: 1, output: 2 };
const TICKS_PER_SECOND = 20;

export function inject(bot, ops, { Vec3, items: { itemIdOf, toItem } }) {
  const itemId = (nameOrId) => itemIdOf(ops, nameOrId);
  const transfer = (direction, itemType, count, slot = null) =>
    ops.op_odyssey_container_transfer({ direction, id: itemId(itemType), count: count ?? null, slot });
  const open = async (block, method) => {
    if (!block || !block.position) {
      throw new TypeError(`bot.${method} expects a block, e.g. bot.blockAt(position)`);
    }
    return ops.op_odyssey_open_container(new Vec3(block.position).floored());
  };

  /** What every container window has. */
  const windowOf = (size) => ({
    inventoryStart: size,
    containerItems: () => ops.op_odyssey_container_items().map(toItem),
    findContainerItem(itemType) {
      const id = itemId(itemType);
      return this.containerItems().find((item) => item.type === id) ?? null;
    },
    items: () => bot.inventory.items(),
    close: () => ops.op_odyssey_close_window(),
  });

  bot.openContainer = async (block) => {
    const window = windowOf(await open(block, "openContainer"));
    return {
      ...window,
      /** Takes `count` (all when null) of an item out of the container. */
      withdraw: async (itemType, _metadata = null, count = null) => {
        await transfer("withdraw", itemType, count);
      },
      /** Puts `count` (all when null) of an item into the container. */
      deposit: async (itemType, _metadata = null, count = null) => {
        await transfer("deposit", itemType, count);
      },
    };
  };
  bot.openChest = bot.openContainer;

  bot.openFurnace = async (block) => {
    const window = windowOf(await open(block, "openFurnace"));
    const itemIn = (slot) => window.containerItems().find((item) => item.slot === slot) ?? null;
    const take = async (slot) => {
      const item = itemIn(slot);
      if (item) await transfer("withdraw", item.type, null, slot);
      return item;
    };
    // Properties 0-3: fuel ticks left, fuel ticks in all, cook ticks done, cook ticks needed.
    const data = () => ops.op_odyssey_window_data();
    return {
      ...window,
      inputItem: () => itemIn(FURNACE.input),
      fuelItem: () => itemIn(FURNACE.fuel),
      outputItem: () => itemIn(FURNACE.output),
      putInput: (itemType, _metadata = null, count = 1) => transfer("deposit", itemType, count, FURNACE.input),
      putFuel: (itemType, _metadata = null, count = 1) => transfer("deposit", itemType, count, FURNACE.fuel),
      takeInput: () => take(FURNACE.input),
      takeFuel: () => take(FURNACE.fuel),
      takeOutput: () => take(FURNACE.output),
      /** The fuel left, 0-1. */
      get fuel() {
        const values = data();
        return values[1] ? values[0] / values[1] : 0;
      },
      get fuelSeconds() {
        return (data()[0] ?? 0) / TICKS_PER_SECOND;
      },
      /** How far the item in progress is, 0-1. */
      get progress() {
        const values = data();
        return values[3] ? values[2] / values[3] : 0;
      },
      get progressSeconds() {
        return (data()[2] ?? 0) / TICKS_PER_SECOND;
      },
    };
  };

  bot.closeWindow = () => ops.op_odyssey_close_window();
}
