skill({
  category: "breed",
  description: "Breeds two chickens standing within 8 blocks of each other (exploring when " +
    "no such pair is near): feeds each a wheat seed and waits up to 10 s for a chick to " +
    "appear. Collects 2 wheat seeds first when short. Returns whether a baby appeared.",
  requires: [{ item: "wheat_seeds", count: 2, via: "collectWheatSeeds" }],
});
async function breedChicken(bot) {
  return (await gatherRequirements(bot, breedChicken)) && (await breedAnimals(bot, "chicken"));
}
