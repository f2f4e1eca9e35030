skill({
  category: "primitive",
  description: "Makes sure the inventory holds what a skill declares in its requires for " +
    "`runs` runs: for each item that is short, calls the declared provider skill enough " +
    "times (once, with a count, when the provider takes one). Returns true when all is " +
    "there; otherwise chats \"I cannot make X because I need: ...\" and returns false.",
});
async function gatherRequirements(bot, skill, runs = 1) {
  const short = [];
  for (const { item, count = 1, via, keep = false, per = 1 } of skill.meta?.requires ?? []) {
    const needed = keep ? count : count * Math.ceil(runs / per);
    let have = countItems(bot, item);
    if (have < needed && via) {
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
      have = countItems(bot, item);
    }
    if (have < needed) short.push(`${needed - have} more ${Array.isArray(item) ? item.join(" or ") : item}`);
  }
  if (short.length === 0) return true;
  const product = skill.meta?.yields?.[0]?.item ?? skill.name;
  bot.chat(`I cannot make ${product} because I need: ${short.join(", ")}`);
  return false;
}
