skill({
  category: "collect",
  description: "Fills a bucket with water from the nearest water source within 32 blocks " +
    "(exploring when none is near): looks at the source and uses the bucket. Crafts a bucket " +
    "first when there is none. Yields 1 water_bucket.",
  requires: [{ item: "bucket", via: "craftBucket" }],
  yields: [{ item: "water_bucket" }],
});
async function collectWaterWithBucket(bot) {
  return (await gatherRequirements(bot, collectWaterWithBucket)) && (await fillBucket(bot, "water"));
}
