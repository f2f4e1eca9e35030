skill({
  category: "kill",
  description: "Kills one rabbit within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "rabbit_hide and rabbit.",
  yields: [{ item: "rabbit_hide" }, { item: "rabbit" }],
});
async function killOneRabbit(bot) {
  if (!(await findEntityOrExplore(bot, "rabbit"))) return false;
  return await killMob(bot, "rabbit", 300);
}
