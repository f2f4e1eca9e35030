skill({
  category: "primitive",
  description: "Returns the first item named `name` in the list `items` (such as " +
    "bot.inventory.items() or a chest's containerItems()), or null. Synchronous.",
});
function itemByName(items, name) {
  return (items ?? []).find((item) => item && item.name === name) ?? null;
}
