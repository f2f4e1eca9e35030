skill({
  category: "kill",
  description: "Kills one enderman within 48 blocks, exploring when none is near, with the best " +
    "sword (or axe) carried, and picks up what it drops. Needs nothing (a sword helps); " +
    "yields ender_pearl.",
  yields: [{ item: "ender_pearl" }],
});
async function killOneEnderman(bot) {
  if (!(await findEntityOrExplore(bot, "enderman"))) return false;
  return await killMob(bot, "enderman", 300);
}
