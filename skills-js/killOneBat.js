skill({
  category: "kill",
  description: "Kills one bat within 48 blocks, exploring when none is near, with the best sword (or " +
    "axe) carried. Needs nothing (a sword helps). Bats fly in caves and dark places; one " +
    "drops nothing, so this is for the kill itself.",
});
async function killOneBat(bot) {
  if (!(await findEntityOrExplore(bot, "bat"))) return false;
  return await killMob(bot, "bat", 300);
}
