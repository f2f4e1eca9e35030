skill({
  category: "kill",
  description: "Kills one skeleton within 48 blocks, exploring when none is near, with the best " +
    "sword (or axe) carried, and picks up what it drops. Needs nothing (a sword helps); " +
    "yields bone and arrow.",
  yields: [{ item: "bone" }, { item: "arrow" }],
});
async function killOneSkeleton(bot) {
  if (!(await findEntityOrExplore(bot, "skeleton"))) return false;
  return await killMob(bot, "skeleton", 300);
}
