skill({
  category: "other",
  description: "Tills a dirt or grass block with air above, next to the bot when there is " +
    "one (else the nearest within 32 blocks), into farmland with a hoe, crafting a wooden " +
    "hoe first when none is carried. Returns true once the block is farmland.",
  requires: [{ item: "*_hoe", via: "craftWoodenHoe", keep: true }],
});
async function hoeFarmland(bot) {
  return (await gatherRequirements(bot, hoeFarmland)) && (await tillSoil(bot)) !== null;
}
