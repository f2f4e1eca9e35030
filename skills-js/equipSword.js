skill({
  category: "primitive",
  description: "Equips the best sword in the inventory (netherite, diamond, iron, copper, stone, " +
    "golden, wooden). Returns true when one is in hand; false, with a chat, when there is none.",
});
async function equipSword(bot) {
  return await equipBestTool(bot, "sword");
}
