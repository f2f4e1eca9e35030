skill({
  category: "equip",
  description: "Equips the best hoe carried (netherite, diamond, iron, copper, stone, " +
    "golden, wooden), crafting a wooden hoe first when there is none. Returns true with a " +
    "hoe in hand.",
  requires: [{ item: "*_hoe", via: "craftWoodenHoe", keep: true }],
});
async function equipHoeOrCraftOne(bot) {
  return (await gatherRequirements(bot, equipHoeOrCraftOne)) && (await equipHoe(bot));
}
