// Builds the `bot` object that skills receive, one plugin per capability, as Mineflayer does.
export function createBot(ops, plugins, shared) {
  const bot = {};
  for (const plugin of plugins) plugin.inject(bot, ops, shared);
  return bot;
}
