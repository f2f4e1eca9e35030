// `bot.tool.equipForBlock`: the best tool of the inventory for a block, as mineflayer-tool.
// Better tiers first (26.1 copper tools sit between iron and stone); golden tools mine fast
// but harvest only what wooden ones do.
const TIERS = ["netherite", "diamond", "iron", "copper", "stone", "golden", "wooden"];
const TOOL_KINDS = ["pickaxe", "axe", "shovel", "hoe", "sword"];

export function inject(bot) {
  /**
   * The tool kinds that mine a block faster: from its material ("mineable/pickaxe;...") and
   * from the tools that harvest it (26.1's ores have the material "incorrect_for_wooden_tool").
   */
  const kindsFor = (info) => {
    const fromMaterial = String(info?.material ?? "").split(";").map((part) => part.replace("mineable/", ""));
    const fromTools = (info?.harvestTools ?? []).map((id) => bot.registry.items[id]?.name.split("_").pop());
    return TOOL_KINDS.filter((kind) => fromMaterial.includes(kind) || fromTools.includes(kind));
  };
  const tier = (item) => {
    const index = TIERS.indexOf(item.name.split("_")[0]);
    return index === -1 ? TIERS.length : index;
  };

  bot.tool = {
    /**
     * Equips the best tool for `block` and returns it, or returns null when no tool helps.
     * With `requireHarvest`, throws when the block needs a tool the inventory lacks.
     */
    async equipForBlock(block, { requireHarvest = false } = {}) {
      const info = bot.registry.blocksByName[block.name];
      const kinds = kindsFor(info);
      const harvestTools = info?.harvestTools;
      const canHarvest = (item) => !harvestTools || harvestTools.includes(item.type);
      const candidates = bot.inventory.items()
        .filter((item) => kinds.some((kind) => item.name.endsWith(`_${kind}`)))
        .sort((a, b) => Number(canHarvest(b)) - Number(canHarvest(a)) || tier(a) - tier(b));
      const best = candidates[0];
      if (requireHarvest && harvestTools && !(best && canHarvest(best))) {
        const names = harvestTools.map((id) => bot.registry.items[id]?.name).filter(Boolean);
        throw new Error(`no tool in the inventory can harvest ${block.name}; it needs one of: ${names.join(", ")}`);
      }
      if (!best) return null;
      if (bot.heldItem?.slot !== best.slot) await bot.equip(best, "hand");
      return best;
    },
  };
}
