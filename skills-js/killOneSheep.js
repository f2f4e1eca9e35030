skill({
  category: "kill",
  description: "Kills one sheep within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "mutton and white_wool. An unsheared sheep also drops a wool of its colour (white for " +
    "most).",
  yields: [{ item: "mutton" }, { item: "white_wool" }],
});
async function killOneSheep(bot) {
  if (!(await findEntityOrExplore(bot, "sheep"))) return false;
  return await killMob(bot, "sheep", 300);
}
