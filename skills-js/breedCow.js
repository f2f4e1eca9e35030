skill({
  category: "breed",
  description: "Breeds two cows standing within 8 blocks of each other (exploring when " +
    "no such pair is near): feeds each a wheat and waits up to 10 s for a calf to " +
    "appear. Collects 2 wheat first when short. Returns whether a baby appeared.",
  requires: [{ item: "wheat", count: 2, via: "collectWheat" }],
});
async function breedCow(bot) {
  return (await gatherRequirements(bot, breedCow)) && (await breedAnimals(bot, "cow"));
}
