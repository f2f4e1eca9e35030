skill({
  category: "equip",
  description: "Equips the best axe carried (netherite, diamond, iron, copper, stone, " +
    "golden, wooden), crafting a wooden axe first when there is none. Returns true with a " +
    "axe in hand.",
  requires: [{ item: "*_axe", via: "craftWoodenAxe", keep: true }],
});
async function equipAxeOrCraftOne(bot) {
  return (await gatherRequirements(bot, equipAxeOrCraftOne)) && (await equipAxe(bot));
}
