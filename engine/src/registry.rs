//! `bot.registry` (`mcData`) an entry at a time. The tables live once in the process, parsed
//! from the registry the binary carries; each engine turns into JavaScript objects only the
//! entries its skills read. Parsed whole in every engine they cost about 5 MiB of heap each
//! (`blockAt` alone reads `blocks`), which a process serving many bots pays once per bot.

use std::collections::HashMap;
use std::sync::LazyLock;

use indexmap::IndexMap;
use serde::Deserialize;
use serde_json::value::RawValue;

/// The tables that are lists of entries with an `id` and a `name`.
const LISTS: [&str; 4] = ["items", "blocks", "foods", "entities"];

/// Each entry is kept as its JSON text: a tree of `serde_json::Value`s would take several times
/// the registry's 760 KB for the process's life.
struct List {
    entries: Vec<Box<str>>,
    ids: Vec<Option<i64>>,
    by_id: HashMap<i64, usize>,
    /// Names, then the old names (`aliases`) of entries this list has.
    by_name: HashMap<String, usize>,
    /// The names in order, as `Object.keys(mcData.itemsByName)` lists them (no aliases).
    names: Vec<String>,
}

/// A table that is an object (`recipes`): its entries' JSON by key, and the keys in order.
struct Object {
    entries: HashMap<String, Box<str>>,
    keys: Vec<String>,
}

struct Tables {
    lists: HashMap<&'static str, List>,
    objects: HashMap<String, Object>,
    /// The other fields (`version`, ...), as JSON.
    fields: HashMap<String, Box<str>>,
}

/// What the tables read of a list's entry to index it; the rest stays text.
#[derive(Default, Deserialize)]
struct Named {
    id: Option<i64>,
    #[serde(default)]
    name: String,
}

/// The registry's parts are read as slices of its text (`RawValue`), never as a tree of
/// `serde_json::Value`s: that tree lived only while the tables were built, but the process
/// kept the memory it took (one bot in `bench bots`, debug build: 56.7 MiB idle and 70.6
/// acting with it, 57.5 and 60.2 without).
static TABLES: LazyLock<Tables> = LazyLock::new(|| {
    let whole: IndexMap<String, &'static RawValue> =
        serde_json::from_str(protocol::registry::REGISTRY_JSON)
            .expect("the bundled registry is a JSON object");
    let aliases: Vec<(String, String)> = whole
        .get("aliases")
        .and_then(|aliases| serde_json::from_str::<IndexMap<String, String>>(aliases.get()).ok())
        .map(|aliases| aliases.into_iter().collect())
        .unwrap_or_default();
    let lists = LISTS
        .into_iter()
        .map(|table| {
            let entries: Vec<&RawValue> = whole
                .get(table)
                .and_then(|entries| serde_json::from_str(entries.get()).ok())
                .unwrap_or_default();
            (table, list(entries, &aliases))
        })
        .collect();
    let mut objects = HashMap::new();
    let mut fields = HashMap::new();
    for (key, value) in whole {
        if LISTS.contains(&key.as_str()) {
            continue;
        }
        if let Ok(object) = serde_json::from_str::<IndexMap<String, &RawValue>>(value.get()) {
            let keys = object.keys().cloned().collect();
            let entries = object
                .into_iter()
                .map(|(key, entry)| (key, entry.get().into()))
                .collect();
            objects.insert(key, Object { entries, keys });
        } else {
            fields.insert(key, value.get().into());
        }
    }
    Tables {
        lists,
        objects,
        fields,
    }
});

fn list(entries: Vec<&RawValue>, aliases: &[(String, String)]) -> List {
    let named: Vec<Named> = entries
        .iter()
        .map(|entry| serde_json::from_str(entry.get()).unwrap_or_default())
        .collect();
    let names: Vec<String> = named.iter().map(|entry| entry.name.clone()).collect();
    let mut by_name: HashMap<String, usize> = names
        .iter()
        .enumerate()
        .map(|(position, name)| (name.clone(), position))
        .collect();
    for (old, new) in aliases {
        if let Some(&position) = by_name.get(new) {
            by_name.entry(old.clone()).or_insert(position);
        }
    }
    let ids: Vec<Option<i64>> = named.iter().map(|entry| entry.id).collect();
    let by_id = ids
        .iter()
        .enumerate()
        .filter_map(|(position, id)| Some(((*id)?, position)))
        .collect();
    List {
        entries: entries
            .into_iter()
            .map(|entry| entry.get().into())
            .collect(),
        ids,
        by_id,
        by_name,
        names,
    }
}

/// The position in `table` of the entry named (or, without `by_name`, numbered) `key`.
pub(crate) fn find(table: &str, by_name: bool, key: &str) -> Option<usize> {
    let list = TABLES.lists.get(table)?;
    if by_name {
        list.by_name.get(key).copied()
    } else {
        list.by_id.get(&key.parse().ok()?).copied()
    }
}

/// The entry at `position` of `table`, as JSON.
pub(crate) fn entry(table: &str, position: usize) -> Option<String> {
    Some(TABLES.lists.get(table)?.entries.get(position)?.to_string())
}

pub(crate) fn len(table: &str) -> usize {
    TABLES.lists.get(table).map_or(0, |list| list.entries.len())
}

/// The keys `Object.keys` lists: the names or the ids of `table`'s entries in order, or the
/// keys of a table that is an object (`recipes`).
pub(crate) fn keys(table: &str, by_name: bool) -> Vec<String> {
    match TABLES.lists.get(table) {
        Some(list) if by_name => list.names.clone(),
        Some(list) => list.ids.iter().flatten().map(i64::to_string).collect(),
        None => TABLES
            .objects
            .get(table)
            .map(|object| object.keys.clone())
            .unwrap_or_default(),
    }
}

/// `key` of the registry's other parts: a field (`version`), or an entry of a table that is an
/// object (`recipes`, `key` then the item id), as JSON; `null` when there is none.
pub(crate) fn part(section: &str, key: Option<&str>) -> String {
    let found = match key {
        Some(key) => TABLES
            .objects
            .get(section)
            .and_then(|object| object.entries.get(key)),
        None => TABLES.fields.get(section),
    };
    found.map_or_else(|| "null".to_string(), |json| json.to_string())
}

#[cfg(test)]
mod tests {
    #[test]
    fn entries_are_found_by_id_name_and_old_name() {
        let by_name = super::find("items", true, "oak_log").unwrap();
        let entry: serde_json::Value =
            serde_json::from_str(&super::entry("items", by_name).unwrap()).unwrap();
        assert_eq!(entry["name"], "oak_log");
        let id = entry["id"].as_i64().unwrap().to_string();
        assert_eq!(super::find("items", false, &id), Some(by_name));
        let old = super::find("items", true, "leather_cap").unwrap();
        assert_eq!(super::find("items", true, "leather_helmet"), Some(old));
        assert!(!super::keys("items", true).contains(&"leather_cap".to_string()));
        assert_eq!(super::keys("items", false).len(), super::len("items"));
        assert_eq!(super::find("items", true, "no_such_item"), None);
        assert_eq!(super::find("items", false, "not a number"), None);
        assert_eq!(super::part("version", None), "\"26.1\"");
        let planks = super::find("items", true, "oak_planks").unwrap();
        let planks: serde_json::Value =
            serde_json::from_str(&super::entry("items", planks).unwrap()).unwrap();
        let recipes = super::part("recipes", Some(&planks["id"].to_string()));
        assert!(recipes.starts_with('['), "{recipes}");
        assert_eq!(
            super::part("recipes", Some(&id)),
            "null",
            "logs are not crafted"
        );
        assert_eq!(super::part("recipes", Some("-1")), "null");
    }
}
