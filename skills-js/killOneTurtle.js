skill({
  category: "kill",
  description: "Kills one turtle within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "seagrass.",
  yields: [{ item: "seagrass" }],
});
async function killOneTurtle(bot) {
  if (!(await findEntityOrExplore(bot, "turtle"))) return false;
  return await killMob(bot, "turtle", 300);
}
