skill({
  category: "kill",
  description: "Kills one zombie within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "rotten_flesh.",
  yields: [{ item: "rotten_flesh" }],
});
async function killOneZombie(bot) {
  if (!(await findEntityOrExplore(bot, "zombie"))) return false;
  return await killMob(bot, "zombie", 300);
}
