skill({
  category: "craft",
  description: "Crafts 6 scaffolding at a crafting table from 6 bamboo and 1 string, collecting, " +
    "hunting and crafting whatever is missing first. Yields 6 scaffolding.",
  requires: [
    { item: "crafting_table", via: "craftCraftingTable", keep: true },
    { item: "bamboo", count: 6, via: "collectBamboo" },
    { item: "string", count: 1, via: "killOneSpider" },
  ],
  yields: [{ item: "scaffolding", count: 6 }],
});
async function craftScaffolding(bot) {
  return (await gatherRequirements(bot, craftScaffolding)) && (await craftItem(bot, "scaffolding", 6));
}
