skill({
  category: "primitive",
  description: "Equips the best tool of one kind (\"sword\", \"pickaxe\", \"axe\", \"shovel\" or " +
    "\"hoe\") the inventory holds, best tier first: netherite, diamond, iron, copper, stone, " +
    "golden, wooden. Returns true when one is in hand, false (after a chat) when there is none.",
});
async function equipBestTool(bot, kind) {
  const KINDS = ["sword", "pickaxe", "axe", "shovel", "hoe"];
  if (!KINDS.includes(kind)) throw new Error(`equipBestTool: kind must be one of ${KINDS.join(", ")}, got ${kind}`);
  // Golden tools are fast but break at once and harvest only what wooden ones do.
  const TIERS = ["netherite", "diamond", "iron", "copper", "stone", "golden", "wooden"];
  const carried = bot.inventory.items();
  for (const tier of TIERS) {
    const tool = carried.find((item) => item.name === `${tier}_${kind}`);
    if (!tool) continue;
    if (bot.heldItem?.name !== tool.name) await bot.equip(tool, "hand");
    return true;
  }
  bot.chat(`I have no ${kind} to equip`);
  return false;
}
