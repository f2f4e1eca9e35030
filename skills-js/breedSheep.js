skill({
  category: "breed",
  description: "Breeds two sheep standing within 8 blocks of each other (exploring when " +
    "no such pair is near): feeds each a wheat and waits up to 10 s for a lamb to " +
    "appear. Collects 2 wheat first when short. Returns whether a baby appeared.",
  requires: [{ item: "wheat", count: 2, via: "collectWheat" }],
});
async function breedSheep(bot) {
  return (await gatherRequirements(bot, breedSheep)) && (await breedAnimals(bot, "sheep"));
}
