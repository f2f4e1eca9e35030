skill({
  category: "kill",
  description: "Kills one cow within 48 blocks, exploring when none is near, with the best sword (or " +
    "axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "leather and beef.",
  yields: [{ item: "leather" }, { item: "beef" }],
});
async function killOneCow(bot) {
  if (!(await findEntityOrExplore(bot, "cow"))) return false;
  return await killMob(bot, "cow", 300);
}
