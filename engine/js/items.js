// Item helpers the plugins share: names or ids to ids, and Mineflayer's Item shape.

/** An item id from an id or a name; an unknown name throws, naming the closest item. */
export function itemIdOf(ops, nameOrId) {
  return typeof nameOrId === "number" ? nameOrId : ops.op_odyssey_item_id(String(nameOrId));
}

/** Mineflayer's Item shape for a slot the ops return. */
export function toItem({ slot, name, type, count, displayName, stackSize }) {
  return { slot, name, type, count, displayName, stackSize, metadata: 0, nbt: null };
}
