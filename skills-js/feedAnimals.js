skill({
  category: "primitive",
  description: "Feeds `count` pairs of animals of `type` (or of whichever kind is near and " +
    "whose breeding food is carried) within 32 blocks, so that they breed: cows, sheep and " +
    "goats take wheat, pigs carrots, potatoes or beetroots, chickens seeds, rabbits carrots or " +
    "dandelions, horses golden carrots or apples. Returns how many animals it fed.",
});
async function feedAnimals(bot, count = 1, type = null) {
  const FOOD = {
    cow: ["wheat"], mooshroom: ["wheat"], sheep: ["wheat"], goat: ["wheat"],
    pig: ["carrot", "potato", "beetroot"],
    chicken: ["wheat_seeds", "beetroot_seeds", "melon_seeds", "pumpkin_seeds", "torchflower_seeds", "pitcher_pod"],
    rabbit: ["carrot", "golden_carrot", "dandelion"],
    horse: ["golden_carrot", "golden_apple", "enchanted_golden_apple"],
    donkey: ["golden_carrot", "golden_apple", "enchanted_golden_apple"],
    llama: ["hay_block"], camel: ["cactus"], turtle: ["seagrass"], panda: ["bamboo"],
    fox: ["sweet_berries", "glow_berries"], frog: ["slime_ball"], armadillo: ["spider_eye"],
  };
  const carriedFood = (kind) => (FOOD[kind] ?? []).find((name) => bot.inventory.count(name) > 0) ?? null;
  const near = (entity) => entity.position.distanceTo(bot.entity.position) <= 32;
  let kind = type;
  if (kind !== null && !FOOD[kind]) {
    bot.chat(`I do not know what ${kind} eats to breed (I know ${Object.keys(FOOD).join(", ")})`);
    return 0;
  }
  if (kind === null) {
    const candidate = bot.nearestEntity((entity) => FOOD[entity.name] && near(entity) && carriedFood(entity.name));
    if (!candidate) {
      const seen = bot.nearestEntity((entity) => FOOD[entity.name] && near(entity));
      if (seen) bot.chat(`I cannot feed the ${seen.name} because I need: 1 more ${FOOD[seen.name][0]}`);
      else bot.chat("No farm animal nearby, please explore first");
      return 0;
    }
    kind = candidate.name;
  }
  const fed = new Set();
  const key = (entity) => entity.uuid ?? entity.id;
  // The second of a pair must stand within 8 blocks of the first, or they will not breed.
  const nearestTo = (from, accept) => Object.values(bot.entities).filter(accept)
    .sort((a, b) => a.position.distanceTo(from) - b.position.distanceTo(from))[0] ?? null;
  let mate = null;
  let feedings = 0;
  while (feedings < count * 2) {
    const food = carriedFood(kind);
    if (!food) {
      bot.chat(`I cannot feed more ${kind} because I need: 1 more ${FOOD[kind][0]}`);
      break;
    }
    const animal = nearestTo(mate?.position ?? bot.entity.position, (entity) => entity.name === kind && near(entity) &&
      !fed.has(key(entity)) && (!mate || entity.position.distanceTo(mate.position) <= 8));
    if (!animal) {
      if (feedings === 0) bot.chat(`No ${kind} nearby, please explore first`);
      break;
    }
    fed.add(key(animal));
    const { x, y, z } = animal.position.floored();
    try {
      await bot.pathfinder.goto(new GoalNear(x, y, z, 2));
    } catch {
      continue; // unreachable: try the next one
    }
    if (!bot.entities[animal.id]) continue;
    await bot.equip(food, "hand");
    // The bot can see an entity out of reach for a tick while its position updates: look
    // again and retry a few times before giving up on this animal.
    let fedThis = false;
    for (let attempt = 0; attempt < 3 && !fedThis; attempt++) {
      const live = bot.entities[animal.id];
      if (!live) break;
      await bot.lookAt(live.position.offset(0, (live.height ?? 1) / 2, 0));
      try {
        await bot.activateEntity(live);
        fedThis = true;
      } catch (err) {
        if (attempt === 2) bot.chat(`I could not feed the ${kind}: ${err.message}`);
        await bot.waitForTicks(4);
      }
    }
    if (!fedThis) continue;
    feedings += 1;
    mate = feedings % 2 === 1 ? animal : null;
    await bot.waitForTicks(5);
  }
  if (feedings > 0) bot.chat(`I fed ${feedings} ${kind}`);
  if (feedings % 2 === 1) bot.chat(`Only ${feedings} ${kind} fed: breeding needs them in pairs`);
  return feedings;
}
