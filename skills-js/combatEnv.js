skill({
  category: "primitive",
  description: "Benchmark set-up (the bot must be op): builds a closed sea-lantern arena " +
    "centred on the bot, `2r+1` blocks across and `h+1` high with its floor at height `y`, " +
    "air inside, and teleports the bot onto the middle of its floor; difficulty goes to " +
    "peaceful while it builds, then easy. Throws when the box would exceed vanilla's fill " +
    "limit of 32768 blocks or leave the world's height (-64 to 319).",
});
async function combatEnv(bot, h = 10, r = 15, y = 100) {
  const FILL_LIMIT = 32768;
  const volume = (2 * r + 1) * (2 * r + 1) * (h + 1);
  if (volume > FILL_LIMIT) throw new Error(`combatEnv: the arena would be ${volume} blocks, more than ${FILL_LIMIT}`);
  if (y < -64 || y + h > 319) throw new Error(`combatEnv: an arena from y ${y} to ${y + h} leaves the world`);
  const centre = bot.entity.position.floored();
  // The floor under the bot and the corner a fill reaches last: the whole box is there.
  const built = () => [new Vec3(centre.x, y, centre.z), new Vec3(centre.x + r, y + h, centre.z + r)]
    .every((pos) => bot.blockAt(pos)?.name === "sea_lantern");
  const inside = () => Math.abs(bot.entity.position.y - (y + 1)) < 1.5 &&
    bot.entity.position.xzDistanceTo(centre.offset(0.5, 0, 0.5)) < 1;
  const said = [];
  const listen = (message) => said.push(message);
  bot.on("messagestr", listen);
  try {
    bot.chat("/difficulty peaceful");
    bot.chat(`/fill ${centre.x - r} ${y} ${centre.z - r} ${centre.x + r} ${y + h} ${centre.z + r} sea_lantern hollow`);
    for (let tick = 0; tick < 600 && !built(); tick++) await bot.waitForTicks(1);
    if (!built()) throw new Error(`combatEnv: the arena was not built (the server said: ${said.join(" | ") || "nothing"})`);
    // Only onto a finished floor.
    bot.chat(`/tp ${bot.username} ${centre.x + 0.5} ${y + 1}.0 ${centre.z + 0.5}`);
    for (let tick = 0; tick < 100 && !inside(); tick++) await bot.waitForTicks(1);
    if (!inside()) throw new Error("combatEnv: the server did not teleport the bot into the arena");
    bot.chat("/difficulty easy");
  } finally {
    bot.removeListener("messagestr", listen);
  }
  return { centre: { x: centre.x, y: y + 1, z: centre.z }, radius: r, height: h };
}
