// `bot.openContainer` / `bot.openChest`: a window onto a chest's slots, Mineflayer's Window.
export function inject(bot, ops, { Vec3 }) {
  const itemId = (nameOrId) => typeof nameOrId === "number" ? nameOrId : ops.op_odyssey_item_id(String(nameOrId));
  const toItem = ({ slot, name, type, count, displayName, stackSize }) =>
    ({ slot, name, type, count, displayName, stackSize, metadata: 0, nbt: null });
  const transfer = (direction, itemType, count) =>
    ops.op_odyssey_container_transfer({ direction, id: itemId(itemType), count: count ?? null });

  bot.openContainer = async (block) => {
    if (!block || !block.position) {
      throw new TypeError("bot.openContainer expects a block, e.g. bot.blockAt(position)");
    }
    const size = await ops.op_odyssey_open_container(new Vec3(block.position).floored());
    return {
      type: "minecraft:generic_9x3",
      inventoryStart: size,
      containerItems: () => ops.op_odyssey_container_items().map(toItem),
      findContainerItem(itemType) {
        const id = itemId(itemType);
        return this.containerItems().find((item) => item.type === id) ?? null;
      },
      items: () => bot.inventory.items(),
      /** Takes `count` (all when null) of an item out of the container. */
      withdraw: async (itemType, _metadata = null, count = null) => {
        await transfer("withdraw", itemType, count);
      },
      /** Puts `count` (all when null) of an item into the container. */
      deposit: async (itemType, _metadata = null, count = null) => {
        await transfer("deposit", itemType, count);
      },
      close: () => ops.op_odyssey_close_window(),
    };
  };
  bot.openChest = bot.openContainer;
  bot.closeWindow = () => ops.op_odyssey_close_window();
}
