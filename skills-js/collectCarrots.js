skill({
  category: "collect",
  description: "Harvests one ripe carrot crop (age 7) within 32 blocks with bot.dig, " +
    "exploring when none is near, and picks up the carrots it drops (1 to 4). Needs " +
    "nothing; yields at least 1 carrot.",
  yields: [{ item: "carrot" }],
});
async function collectCarrots(bot) {
  const ripe = (block) => block.name === "carrots" && block.getProperties().age === 7;
  return await harvestBlocks(bot, "carrot", 1, ripe, { label: "ripe carrots" });
}
