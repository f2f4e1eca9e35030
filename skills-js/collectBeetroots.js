skill({
  category: "collect",
  description: "Harvests one ripe beetroot crop (age 3) within 32 blocks with bot.dig, " +
    "exploring when none is near, and picks up the beetroot and seeds it drops. Needs " +
    "nothing; yields 1 beetroot.",
  yields: [{ item: "beetroot" }],
});
async function collectBeetroots(bot) {
  const ripe = (block) => block.name === "beetroots" && block.getProperties().age === 3;
  return await harvestBlocks(bot, "beetroot", 1, ripe, { label: "ripe beetroots" });
}
