// `bot.recipesAll` / `bot.recipesFor`: 26.1's crafting recipes in Mineflayer's Recipe shape,
// from the registry. (Carrying a recipe out, `bot.craft`, is not here yet.)
export function inject(bot, ops) {
  const itemId = (nameOrId) => typeof nameOrId === "number" ? nameOrId : ops.op_odyssey_item_id(String(nameOrId));

  /** All recipes that make the item; without a table, only those that fit the 2x2 grid. */
  bot.recipesAll = (itemType, _metadata = null, craftingTable = null) =>
    (bot.registry.recipes[itemId(itemType)] ?? [])
      .map(toRecipe)
      .filter((recipe) => craftingTable || !recipe.requiresTable);

  /** The recipes the inventory has the ingredients for, enough to make `minResultCount`. */
  bot.recipesFor = (itemType, metadata = null, minResultCount = 1, craftingTable = null) =>
    bot.recipesAll(itemType, metadata, craftingTable).filter((recipe) => {
      const times = Math.ceil((minResultCount ?? 1) / recipe.result.count);
      return recipe.delta.every(({ id, count }) => count >= 0 || bot.inventory.count(id) >= -count * times);
    });
}

function toRecipe(raw) {
  const cells = raw.inShape ? raw.inShape.flat() : raw.ingredients;
  const needed = new Map();
  for (const id of cells) {
    if (id !== null && id !== undefined) needed.set(id, (needed.get(id) ?? 0) + 1);
  }
  const rows = raw.inShape?.length ?? 0;
  const columns = raw.inShape ? Math.max(...raw.inShape.map((row) => row.length)) : 0;
  return {
    result: { ...raw.result },
    inShape: raw.inShape ?? null,
    ingredients: raw.ingredients ?? null,
    // What crafting once does to the inventory: ingredients negative, the result positive.
    delta: [...[...needed].map(([id, count]) => ({ id, count: -count })), { id: raw.result.id, count: raw.result.count }],
    requiresTable: raw.inShape ? rows > 2 || columns > 2 : cells.length > 4,
  };
}
