// Crafting: `bot.recipesAll` / `bot.recipesFor` give 26.1's recipes in Mineflayer's Recipe
// shape, from the registry; `bot.craft` carries one out in the inventory or at a table.
export function inject(bot, ops, { Vec3, items: { itemIdOf } }) {
  const itemId = (nameOrId) => itemIdOf(ops, nameOrId);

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

  /** Crafts `recipe` `count` times; `craftingTable` is a placed table's block, needed for 3x3 recipes. */
  bot.craft = async (recipe, count = 1, craftingTable = null) => {
    if (!recipe || !recipe.result || !recipe.delta) {
      throw new TypeError("bot.craft expects a recipe from bot.recipesFor or bot.recipesAll");
    }
    const name = bot.registry.items[recipe.result.id]?.name ?? String(recipe.result.id);
    if (recipe.requiresTable && !craftingTable) {
      throw new Error(`I cannot make ${name} because I need: a crafting table nearby`);
    }
    const missing = recipe.delta
      .filter((entry) => entry.count < 0)
      .map(({ id, count: each }) => ({ id, short: -each * count - bot.inventory.count(id) }))
      .filter(({ short }) => short > 0);
    if (missing.length > 0) {
      const list = missing.map(({ id, short }) => `${short} more ${bot.registry.items[id]?.name ?? id}`);
      throw new Error(`I cannot make ${name} because I need: ${list.join(", ")}`);
    }
    const table = craftingTable ? new Vec3(craftingTable.position).floored() : null;
    const { inShape, ingredients, result } = recipe;
    await ops.op_odyssey_craft({ inShape, ingredients, result }, count, table);
  };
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
