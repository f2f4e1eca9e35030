skill({
  category: "kill",
  description: "Kills one creeper within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "gunpowder. A creeper that explodes first hurts the bot and drops nothing.",
  yields: [{ item: "gunpowder" }],
});
async function killOneCreeper(bot) {
  if (!(await findEntityOrExplore(bot, "creeper"))) return false;
  return await killMob(bot, "creeper", 300);
}
