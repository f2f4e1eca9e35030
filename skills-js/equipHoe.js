skill({
  category: "primitive",
  description: "Equips the best hoe in the inventory (netherite, diamond, iron, copper, stone, " +
    "golden, wooden). Returns true when one is in hand; false, with a chat, when there is none.",
});
async function equipHoe(bot) {
  return await equipBestTool(bot, "hoe");
}
