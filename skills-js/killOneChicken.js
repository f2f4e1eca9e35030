skill({
  category: "kill",
  description: "Kills one chicken within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "feather and chicken.",
  yields: [{ item: "feather" }, { item: "chicken" }],
});
async function killOneChicken(bot) {
  if (!(await findEntityOrExplore(bot, "chicken"))) return false;
  return await killMob(bot, "chicken", 300);
}
