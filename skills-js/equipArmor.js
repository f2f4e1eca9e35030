skill({
  category: "primitive",
  description: "Puts on the best armour the inventory holds for each slot (helmet, " +
    "chestplate, leggings, boots; netherite, diamond, iron, chainmail, golden, copper, " +
    "leather; a turtle helmet ranks with iron) unless something as good is worn, and a shield " +
    "in the off-hand. Returns how many pieces it put on, the shield included.",
});
async function equipArmor(bot) {
  const TIERS = ["netherite", "diamond", "iron", "turtle", "chainmail", "golden", "copper", "leather"];
  const SLOTS = [
    { destination: "head", slot: 5, piece: "helmet" },
    { destination: "torso", slot: 6, piece: "chestplate" },
    { destination: "legs", slot: 7, piece: "leggings" },
    { destination: "feet", slot: 8, piece: "boots" },
  ];
  // Lower is better; Infinity for nothing worn or an item outside the tiers.
  const rank = (item, piece) => {
    if (!item || !item.name.endsWith(`_${piece}`)) return Infinity;
    const tier = TIERS.indexOf(item.name.slice(0, -piece.length - 1));
    return tier === -1 ? Infinity : tier;
  };
  const equipped = [];
  for (const { destination, slot, piece } of SLOTS) {
    const worn = rank(bot.inventory.slots[slot], piece);
    const best = bot.inventory.items()
      .filter((item) => rank(item, piece) < worn)
      .sort((a, b) => rank(a, piece) - rank(b, piece))[0];
    if (!best) continue;
    await bot.equip(best, destination);
    equipped.push(best.name);
  }
  const shield = bot.inventory.findInventoryItem("shield");
  if (shield && bot.inventory.slots[45]?.name !== "shield") {
    await bot.equip(shield, "off-hand");
    equipped.push("shield");
  }
  if (equipped.length > 0) bot.chat(`I put on ${equipped.join(", ")}`);
  return equipped.length;
}
