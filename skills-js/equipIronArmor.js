skill({
  category: "equip",
  description: "Puts on a full set of iron armour (helmet, chestplate, leggings, boots), " +
    "crafting each piece that is neither worn nor carried first, then wears the best armour " +
    "carried. Returns true when all four iron pieces (or better) are worn.",
  requires: [
    { item: "iron_helmet", via: "craftIronHelmet", keep: true },
    { item: "iron_chestplate", via: "craftIronChestplate", keep: true },
    { item: "iron_leggings", via: "craftIronLeggings", keep: true },
    { item: "iron_boots", via: "craftIronBoots", keep: true },
  ],
});
async function equipIronArmor(bot) {
  const PIECES = [
    { piece: "helmet", slot: 5, craft: craftIronHelmet },
    { piece: "chestplate", slot: 6, craft: craftIronChestplate },
    { piece: "leggings", slot: 7, craft: craftIronLeggings },
    { piece: "boots", slot: 8, craft: craftIronBoots },
  ];
  const ironOrBetter = (item, piece) => Boolean(item) && ["iron", "diamond", "netherite"]
    .some((tier) => item.name === `${tier}_${piece}`);
  const short = [];
  for (const { piece, slot, craft } of PIECES) {
    // Worn armour is not in the inventory's storage: count it here, not in gatherRequirements.
    if (ironOrBetter(bot.inventory.slots[slot], piece)) continue;
    if (bot.inventory.count(`iron_${piece}`) === 0) await craft(bot);
    if (bot.inventory.count(`iron_${piece}`) === 0) short.push(`1 more iron_${piece}`);
  }
  if (short.length > 0) {
    bot.chat(`I cannot make iron armour because I need: ${short.join(", ")}`);
    return false;
  }
  await equipArmor(bot);
  return PIECES.every(({ piece, slot }) => ironOrBetter(bot.inventory.slots[slot], piece));
}
