skill({
  category: "kill",
  description: "Kills one pig within 48 blocks, exploring when none is near, with the best sword (or " +
    "axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "porkchop.",
  yields: [{ item: "porkchop" }],
});
async function killOnePig(bot) {
  if (!(await findEntityOrExplore(bot, "pig"))) return false;
  return await killMob(bot, "pig", 300);
}
