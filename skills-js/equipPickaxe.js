skill({
  category: "primitive",
  description: "Equips the best pickaxe in the inventory (netherite, diamond, iron, copper, stone, " +
    "golden, wooden). Returns true when one is in hand; false, with a chat, when there is none.",
});
async function equipPickaxe(bot) {
  return await equipBestTool(bot, "pickaxe");
}
