skill({
  category: "collect",
  description: "Harvests one ripe cocoa pod (age 2) on a jungle tree within 32 blocks, " +
    "exploring when none is near, and picks up its beans. Needs nothing; yields 3 " +
    "cocoa_beans.",
  yields: [{ item: "cocoa_beans", count: 3 }],
});
async function collectCocoaBeans(bot) {
  const ripe = (block) => block.name === "cocoa" && block.getProperties().age === 2;
  return await harvestBlocks(bot, "cocoa_beans", 1, ripe, { label: "ripe cocoa" });
}
