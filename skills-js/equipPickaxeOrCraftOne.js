skill({
  category: "equip",
  description: "Equips the best pickaxe carried (netherite, diamond, iron, copper, stone, " +
    "golden, wooden), crafting a wooden pickaxe first when there is none. Returns true with a " +
    "pickaxe in hand.",
  requires: [{ item: "*_pickaxe", via: "craftWoodenPickaxe", keep: true }],
});
async function equipPickaxeOrCraftOne(bot) {
  return (await gatherRequirements(bot, equipPickaxeOrCraftOne)) && (await equipPickaxe(bot));
}
