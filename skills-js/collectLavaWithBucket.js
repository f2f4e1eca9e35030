skill({
  category: "collect",
  description: "Fills a bucket with lava from the nearest lava source within 32 blocks " +
    "(exploring when none is near), from the edge: looks at the source and uses the bucket. " +
    "Crafts a bucket first when there is none. Yields 1 lava_bucket.",
  requires: [{ item: "bucket", via: "craftBucket" }],
  yields: [{ item: "lava_bucket" }],
});
async function collectLavaWithBucket(bot) {
  return (await gatherRequirements(bot, collectLavaWithBucket)) && (await fillBucket(bot, "lava"));
}
