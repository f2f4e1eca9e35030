skill({
  category: "kill",
  description: "Kills one slime within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "slime_ball. Only the smallest slimes drop slime balls, about half of the time.",
  yields: [{ item: "slime_ball" }],
});
async function killOneSlime(bot) {
  if (!(await findEntityOrExplore(bot, "slime"))) return false;
  return await killMob(bot, "slime", 300);
}
