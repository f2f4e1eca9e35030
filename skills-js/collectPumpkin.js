skill({
  category: "collect",
  description: "Breaks one pumpkin within 32 blocks (with an axe when carried), exploring " +
    "when none is near, and picks it up. Needs nothing; yields 1 pumpkin.",
  yields: [{ item: "pumpkin" }],
});
async function collectPumpkin(bot) {
  return await harvestBlocks(bot, "pumpkin", 1, ["pumpkin"], { maxDigs: 3 });
}
