// The recipe book and the story advancements, unlocked from what a player carries, as vanilla
// does for most of them: a crafting recipe once the player has held one of its ingredients
// (vanilla's recipe advancements mostly wait for "has <ingredient>"), an advancement once the
// player has held one of its items (the story tab's inventory_changed criteria). One recipe
// per result item (minecraft-data lists a variant per plank type where vanilla has one recipe
// with a tag); furnace recipes, and advancements of other triggers (kills, breeding, ...), are
// not emulated. Each unlock goes out as vanilla sends it: recipe_book_add, and an
// advancements update with the criterion's date.
"use strict";

// [id, parent, title, criteria: {name: [items]}] ; any one criterion makes the advancement.
const ADVANCEMENTS = [
  ["story/root", null, "Minecraft", { crafting_table: ["crafting_table"] }],
  ["story/mine_stone", "story/root", "Stone Age", { get_stone: ["cobblestone", "blackstone", "cobbled_deepslate"] }],
  ["story/upgrade_tools", "story/mine_stone", "Getting an Upgrade", { stone_pickaxe: ["stone_pickaxe"] }],
  ["story/smelt_iron", "story/upgrade_tools", "Acquire Hardware", { iron: ["iron_ingot"] }],
  ["story/obtain_armor", "story/smelt_iron", "Suit Up", {
    iron_helmet: ["iron_helmet"], iron_chestplate: ["iron_chestplate"], iron_leggings: ["iron_leggings"], iron_boots: ["iron_boots"]
  }],
  ["story/lava_bucket", "story/smelt_iron", "Hot Stuff", { lava_bucket: ["lava_bucket"] }],
  ["story/iron_tools", "story/smelt_iron", "Isn't It Iron Pick", { iron_pickaxe: ["iron_pickaxe"] }],
  ["story/mine_diamond", "story/iron_tools", "Diamonds!", { diamond: ["diamond"] }],
  ["story/form_obsidian", "story/lava_bucket", "Ice Bucket Challenge", { obsidian: ["obsidian"] }],
  ["story/shiny_gear", "story/mine_diamond", "Cover Me with Diamonds", {
    diamond_helmet: ["diamond_helmet"], diamond_chestplate: ["diamond_chestplate"], diamond_leggings: ["diamond_leggings"], diamond_boots: ["diamond_boots"]
  }]
].map(([id, parent, title, criteria]) => ({ id: `minecraft:${id}`, parent: parent && `minecraft:${parent}`, title, criteria }));

module.exports.server = function (serv) {
  const { registry } = serv;
  // Result item id -> the ids of every ingredient of any of its recipes.
  serv.recipeIngredients = new Map();
  for (const [result, recipes] of Object.entries(registry.recipes)) {
    const ingredients = new Set();
    for (const recipe of recipes) {
      for (const id of (recipe.ingredients || (recipe.inShape || []).flat())) {
        if (id !== null && id !== undefined) ingredients.add(typeof id === "object" ? id.id : id);
      }
    }
    serv.recipeIngredients.set(Number(result), ingredients);
  }
};

module.exports.player = function (player, serv) {
  const { registry } = serv;
  const table = registry.itemsByName.crafting_table.id;
  const unlocked = new Set();
  const made = new Set();
  const slot = (id) => ({ type: "item", data: id });

  function unlockRecipes (held) {
    const entries = [];
    for (const [result, ingredients] of serv.recipeIngredients) {
      if (unlocked.has(result) || ![...ingredients].some((id) => held.has(id))) continue;
      unlocked.add(result);
      entries.push({
        recipe: {
          displayId: result,
          display: {
            type: "crafting_shapeless",
            data: { ingredients: [...ingredients].map(slot), result: slot(result), craftingStation: slot(table) }
          },
          group: 0,
          category: "crafting_misc",
          craftingRequirements: undefined
        },
        flags: { notification: true }
      });
    }
    if (entries.length > 0) player._client.write("recipe_book_add", { entries, replace: false });
  }

  function makeAdvancements (heldNames) {
    const progressMapping = [];
    for (const advancement of ADVANCEMENTS) {
      if (made.has(advancement.id)) continue;
      const met = Object.entries(advancement.criteria).find(([, items]) => items.some((item) => heldNames.has(item)));
      if (!met) continue;
      made.add(advancement.id);
      progressMapping.push({ key: advancement.id, value: [{ criterionIdentifier: met[0], criterionProgress: BigInt(Date.now()) }] });
      serv.info(`${player.username} has made the advancement [${advancement.title}]`);
    }
    if (progressMapping.length > 0) {
      player._client.write("advancements", { reset: false, advancementMapping: [], identifiers: [], progressMapping, showAdvancements: false });
    }
  }

  function check () {
    if (player._client.ended) return;
    const held = new Set(player.inventory.items().map((item) => item.type));
    unlockRecipes(held);
    makeAdvancements(new Set([...held].map((id) => registry.items[id]?.name)));
  }

  player.once("spawned", () => {
    player._client.write("advancements", {
      reset: true,
      advancementMapping: ADVANCEMENTS.map((advancement) => ({
        key: advancement.id,
        value: {
          parentId: advancement.parent || undefined,
          displayData: undefined,
          requirements: [Object.keys(advancement.criteria)],
          sendsTelemtryData: false
        }
      })),
      identifiers: [],
      progressMapping: [],
      showAdvancements: false
    });
    player.inventory.on("updateSlot", check);
    check();
  });
};
