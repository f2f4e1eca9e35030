skill({
  category: "other",
  description: "Stores everything carried except tools, weapons, armour, buckets and food in " +
    "the nearest chest within 32 blocks, placing a chest next to the bot (crafting one " +
    "when needed) when there is none. Returns how many items it deposited.",
});
async function depositIntoChest(bot) {
  const GEAR = ["shears", "fishing_rod", "bow", "crossbow", "trident", "mace", "flint_and_steel", "shield",
    "brush", "spyglass", "compass", "clock", "bucket", "water_bucket", "lava_bucket", "milk_bucket"];
  const TOOL_OR_ARMOUR = /_(pickaxe|axe|shovel|hoe|sword|helmet|chestplate|leggings|boots)$/;
  const keep = (name) => GEAR.includes(name) || TOOL_OR_ARMOUR.test(name) || Boolean(mcData.foodsByName[name]);
  const wanted = {};
  for (const item of bot.inventory.items()) {
    if (!keep(item.name)) wanted[item.name] = (wanted[item.name] ?? 0) + item.count;
  }
  if (Object.keys(wanted).length === 0) {
    bot.chat("I have nothing to deposit besides tools and food");
    return 0;
  }
  const CHESTS = ["chest", "trapped_chest", "barrel"].map((name) => mcData.blocksByName[name].id);
  let chest = bot.findBlock({ matching: CHESTS, maxDistance: 32 });
  if (!chest) chest = await placeChest(bot);
  if (!chest) return 0;
  // placeChest may have crafted the chest from planks: deposit only what is still carried.
  const carried = () => Object.keys(wanted).reduce((total, name) => total + bot.inventory.count(name), 0);
  for (const name of Object.keys(wanted)) wanted[name] = bot.inventory.count(name);
  const before = carried();
  await depositItemIntoChest(bot, chest.position, wanted);
  const deposited = before - carried();
  bot.chat(`I deposited ${deposited} items into the chest`);
  return deposited;
}
