skill({
  category: "kill",
  description: "Kills one spider within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried, and picks up what it drops. Needs nothing (a sword helps); yields " +
    "string.",
  yields: [{ item: "string" }],
});
async function killOneSpider(bot) {
  if (!(await findEntityOrExplore(bot, "spider"))) return false;
  return await killMob(bot, "spider", 300);
}
