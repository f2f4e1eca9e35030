skill({
  category: "make",
  description: "Crafts 8 cookies at a crafting table from 2 wheat and 1 cocoa beans, " +
    "harvesting wheat and cocoa and making a crafting table first when missing. Yields 8 " +
    "cookie.",
  requires: [
    { item: "wheat", count: 2, via: "collectWheat" },
    { item: "cocoa_beans", via: "collectCocoaBeans" },
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
  ],
  yields: [{ item: "cookie", count: 8 }],
});
async function makeCookies(bot) {
  return (await gatherRequirements(bot, makeCookies)) && (await craftItem(bot, "cookie", 8));
}
