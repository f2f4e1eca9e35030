skill({
  category: "equip",
  description: "Equips the best sword carried (netherite, diamond, iron, copper, stone, " +
    "golden, wooden), crafting a wooden sword first when there is none. Returns true with a " +
    "sword in hand.",
  requires: [{ item: "*_sword", via: "craftWoodenSword", keep: true }],
});
async function equipSwordOrCraftOne(bot) {
  return (await gatherRequirements(bot, equipSwordOrCraftOne)) && (await equipSword(bot));
}
