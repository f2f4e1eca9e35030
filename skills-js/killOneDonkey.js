skill({
  category: "kill",
  description: "Kills one donkey within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "leather.",
  yields: [{ item: "leather" }],
});
async function killOneDonkey(bot) {
  if (!(await findEntityOrExplore(bot, "donkey"))) return false;
  return await killMob(bot, "donkey", 300);
}
