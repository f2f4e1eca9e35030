skill({
  category: "primitive",
  description: "Closes the container window that is open (a chest opened by bot.openContainer); " +
    "`chestBlock` only names which chest, for callers written for Voyager. Returns true.",
});
async function closeChest(bot, chestBlock = null) {
  bot.closeWindow(chestBlock);
  return true;
}
