skill({
  category: "kill",
  description: "Kills one horse within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "leather.",
  yields: [{ item: "leather" }],
});
async function killOneHorse(bot) {
  if (!(await findEntityOrExplore(bot, "horse"))) return false;
  return await killMob(bot, "horse", 300);
}
