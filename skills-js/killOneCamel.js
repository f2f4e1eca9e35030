skill({
  category: "kill",
  description: "Kills one camel within 48 blocks, exploring when none is near, with the best sword " +
    "(or axe) carried. Needs nothing (a sword helps). Camels live in deserts; one drops " +
    "nothing, so this is for the kill itself.",
});
async function killOneCamel(bot) {
  if (!(await findEntityOrExplore(bot, "camel"))) return false;
  return await killMob(bot, "camel", 300);
}
