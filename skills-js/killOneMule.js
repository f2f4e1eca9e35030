skill({
  category: "kill",
  description: "Kills one mule within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "leather.",
  yields: [{ item: "leather" }],
});
async function killOneMule(bot) {
  if (!(await findEntityOrExplore(bot, "mule"))) return false;
  return await killMob(bot, "mule", 300);
}
