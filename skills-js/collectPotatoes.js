skill({
  category: "collect",
  description: "Harvests one ripe potato crop (age 7) within 32 blocks with bot.dig, " +
    "exploring when none is near, and picks up the potatoes it drops (1 to 4). Needs " +
    "nothing; yields at least 1 potato.",
  yields: [{ item: "potato" }],
});
async function collectPotatoes(bot) {
  const ripe = (block) => block.name === "potatoes" && block.getProperties().age === 7;
  return await harvestBlocks(bot, "potato", 1, ripe, { label: "ripe potatoes" });
}
