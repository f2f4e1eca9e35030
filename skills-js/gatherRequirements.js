skill({
  category: "primitive",
  description: "Makes sure the inventory holds what a skill declares in its requires for " +
    "`runs` runs: for each item that is short, calls the declared provider skill enough " +
    "times (once, with a count, when the provider takes one), and looks again, since a " +
    "provider may use up what an earlier item gathered. Returns true when all is there; " +
    "otherwise chats \"I cannot make X because I need: ...\" and returns false.",
});
async function gatherRequirements(bot, skill, runs = 1) {
  const requires = (skill.meta?.requires ?? []).map(({ item, count = 1, via, keep = false, per = 1 }) => ({
    item,
    via,
    needed: keep ? count : count * Math.ceil(runs / per),
  }));
  const shortOf = () => requires.filter(({ item, needed }) => countItems(bot, item) < needed);
  // The sticks of a pickaxe are made of the planks gathered for it, and its table of more:
  // each pass makes what is short by then, until all is there or a pass makes nothing.
  for (let pass = 0; pass < 3 && shortOf().length > 0; pass++) {
    let asked = false;
    for (const { item, via, needed } of requires) {
      const have = countItems(bot, item);
      if (have >= needed || !via) continue;
      const provider = globalThis[via];
      const perRun = (provider.meta?.yields ?? [])
        .filter((made) => itemMatches(item, made.item))
        .reduce((sum, made) => sum + (made.count ?? 1), 0) || 1;
      const times = Math.ceil((needed - have) / perRun);
      if (provider.meta?.batch) {
        await provider(bot, times);
      } else {
        for (let i = 0; i < times; i++) await provider(bot);
      }
      asked = true;
    }
    if (!asked) break;
  }
  const short = shortOf().map(({ item, needed }) =>
    `${needed - countItems(bot, item)} more ${Array.isArray(item) ? item.join(" or ") : item}`);
  if (short.length === 0) return true;
  const product = skill.meta?.yields?.[0]?.item ?? skill.name;
  bot.chat(`I cannot make ${product} because I need: ${short.join(", ")}`);
  return false;
}
