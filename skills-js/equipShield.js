skill({
  category: "equip",
  description: "Holds a shield in the off-hand, crafting one first (from 6 planks and an " +
    "iron ingot) when none is carried. Returns true with the shield in the off-hand.",
  requires: [{ item: "shield", via: "craftShield", keep: true }],
});
async function equipShield(bot) {
  const OFF_HAND = 45;
  if (bot.inventory.slots[OFF_HAND]?.name === "shield") return true;
  if (!(await gatherRequirements(bot, equipShield))) return false;
  await bot.equip(bot.inventory.findInventoryItem("shield"), "off-hand");
  const held = bot.inventory.slots[OFF_HAND]?.name === "shield";
  if (held) bot.chat("I equipped shield");
  return held;
}
