skill({
  category: "equip",
  description: "Equips the best shovel carried (netherite, diamond, iron, copper, stone, " +
    "golden, wooden), crafting a wooden shovel first when there is none. Returns true with a " +
    "shovel in hand.",
  requires: [{ item: "*_shovel", via: "craftWoodenShovel", keep: true }],
});
async function equipShovelOrCraftOne(bot) {
  return (await gatherRequirements(bot, equipShovelOrCraftOne)) && (await equipShovel(bot));
}
