skill({
  category: "breed",
  description: "Breeds two pigs standing within 8 blocks of each other (exploring when " +
    "no such pair is near): feeds each a carrot and waits up to 10 s for a piglet to " +
    "appear. Collects 2 carrots first when short. Returns whether a baby appeared.",
  requires: [{ item: "carrot", count: 2, via: "collectCarrots" }],
});
async function breedPig(bot) {
  return (await gatherRequirements(bot, breedPig)) && (await breedAnimals(bot, "pig"));
}
