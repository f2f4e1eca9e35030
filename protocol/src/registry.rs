//! Minecraft 26.1's items, blocks, foods, entities and recipes, from `data/registry-26.1.json`
//! (generated from minecraft-data by `data/generate-registry.js`; the ids match the protocol's).

use std::collections::HashMap;
use std::sync::OnceLock;

use serde::Deserialize;

/// The registry as JSON, for the JS side's `mcData`.
pub const REGISTRY_JSON: &str = include_str!("../data/registry-26.1.json");

#[derive(Debug, Deserialize)]
pub struct ItemInfo {
    pub id: u32,
    pub name: String,
    #[serde(rename = "displayName")]
    pub display_name: String,
    #[serde(rename = "stackSize")]
    pub stack_size: u32,
}

#[derive(Debug, Deserialize)]
pub struct BlockInfoData {
    pub id: u32,
    pub name: String,
    #[serde(rename = "displayName")]
    pub display_name: String,
    pub hardness: Option<f64>,
    #[serde(default)]
    pub drops: Vec<u32>,
    #[serde(rename = "harvestTools")]
    pub harvest_tools: Option<Vec<u32>>,
}

#[derive(Debug, Deserialize)]
struct RegistryFile {
    version: String,
    items: Vec<ItemInfo>,
    blocks: Vec<BlockInfoData>,
    aliases: HashMap<String, String>,
}

/// Lookups by name and id, with the aliases older skills use.
pub struct Registry {
    pub version: String,
    items: Vec<ItemInfo>,
    blocks: Vec<BlockInfoData>,
    item_by_name: HashMap<String, usize>,
    block_by_name: HashMap<String, usize>,
    aliases: HashMap<String, String>,
}

/// A name that is no item or block of this version.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("no {kind} is named {name} in Minecraft 26.1{}", closest_hint(.closest))]
pub struct UnknownName {
    pub kind: &'static str,
    pub name: String,
    pub closest: Option<String>,
}

fn closest_hint(closest: &Option<String>) -> String {
    closest
        .as_ref()
        .map(|name| format!("; did you mean {name}?"))
        .unwrap_or_default()
}

/// The registry of the Minecraft version odyssey speaks.
pub fn registry() -> &'static Registry {
    static REGISTRY: OnceLock<Registry> = OnceLock::new();
    REGISTRY.get_or_init(|| {
        let file: RegistryFile =
            serde_json::from_str(REGISTRY_JSON).expect("the bundled registry is valid JSON");
        let index = |names: Vec<&String>| {
            names
                .into_iter()
                .enumerate()
                .map(|(i, n)| (n.clone(), i))
                .collect()
        };
        Registry {
            version: file.version,
            item_by_name: index(file.items.iter().map(|item| &item.name).collect()),
            block_by_name: index(file.blocks.iter().map(|block| &block.name).collect()),
            items: file.items,
            blocks: file.blocks,
            aliases: file.aliases,
        }
    })
}

impl Registry {
    /// The item named `name` (without `minecraft:`), or an error naming the closest item.
    pub fn item(&self, name: &str) -> Result<&ItemInfo, UnknownName> {
        lookup(name, &self.item_by_name, &self.aliases, "item").map(|i| &self.items[i])
    }

    /// The block named `name`, or an error naming the closest block.
    pub fn block(&self, name: &str) -> Result<&BlockInfoData, UnknownName> {
        lookup(name, &self.block_by_name, &self.aliases, "block").map(|i| &self.blocks[i])
    }

    /// Ids are dense and sorted in minecraft-data's tables, so an id is its index.
    pub fn item_by_id(&self, id: u32) -> Option<&ItemInfo> {
        self.items.get(id as usize).filter(|item| item.id == id)
    }

    pub fn block_by_id(&self, id: u32) -> Option<&BlockInfoData> {
        self.blocks.get(id as usize).filter(|block| block.id == id)
    }
}

fn lookup(
    name: &str,
    by_name: &HashMap<String, usize>,
    aliases: &HashMap<String, String>,
    kind: &'static str,
) -> Result<usize, UnknownName> {
    let name = name.strip_prefix("minecraft:").unwrap_or(name);
    let canonical = aliases.get(name).map(String::as_str).unwrap_or(name);
    by_name.get(canonical).copied().ok_or_else(|| UnknownName {
        kind,
        name: name.to_string(),
        closest: by_name
            .keys()
            .map(|candidate| (strsim::jaro_winkler(name, candidate), candidate))
            .filter(|(score, _)| *score > 0.7)
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, candidate)| candidate.clone()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_match_the_protocol() {
        let registry = registry();
        assert_eq!(registry.block("oak_log").unwrap().id, 49);
        assert_eq!(registry.item("oak_log").unwrap().id, 134);
        assert_eq!(registry.item_by_id(934).unwrap().name, "iron_pickaxe");
        assert_eq!(registry.item("minecraft:stick").unwrap().name, "stick");
    }

    #[test]
    fn old_names_resolve_through_aliases() {
        assert_eq!(
            registry().item("leather_cap").unwrap().name,
            "leather_helmet"
        );
        assert_eq!(
            registry().block("lapis_lazuli_ore").unwrap().name,
            "lapis_ore"
        );
    }

    #[test]
    fn an_unknown_name_suggests_the_closest() {
        let err = registry().item("diamond_pickax").unwrap_err();
        assert_eq!(err.closest.as_deref(), Some("diamond_pickaxe"));
        assert!(
            err.to_string().contains("no item is named diamond_pickax"),
            "{err}"
        );
    }
}
