//! Which items satisfy a requirement: an exact name, a glob (`*_planks`), or a list of either
//! (`["stone_pickaxe", "iron_pickaxe"]`: any one of them).

use std::fmt;

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ItemPattern {
    One(String),
    AnyOf(Vec<String>),
}

impl ItemPattern {
    pub fn alternatives(&self) -> &[String] {
        match self {
            ItemPattern::One(name) => std::slice::from_ref(name),
            ItemPattern::AnyOf(names) => names,
        }
    }

    /// Whether an item (or a simulated item such as `*_planks`) counts for this pattern.
    pub fn matches(&self, item: &str) -> bool {
        self.alternatives()
            .iter()
            .any(|glob| glob_matches(glob, item))
    }
}

impl fmt::Display for ItemPattern {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.alternatives().join(" or "))
    }
}

/// `*` stands for any run of characters; everything else is literal.
pub(crate) fn glob_matches(glob: &str, text: &str) -> bool {
    let mut parts = glob.split('*');
    let first = parts.next().unwrap_or_default();
    let Some(mut rest) = text.strip_prefix(first) else {
        return false;
    };
    let parts: Vec<&str> = parts.collect();
    let Some((last, middle)) = parts.split_last() else {
        return rest.is_empty();
    };
    for part in middle {
        match rest.find(part) {
            Some(at) => rest = &rest[at + part.len()..],
            None => return false,
        }
    }
    rest.len() >= last.len() && rest.ends_with(last)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn globs_match_prefixes_suffixes_and_middles() {
        assert!(glob_matches("*_planks", "oak_planks"));
        assert!(glob_matches("*_planks", "*_planks"));
        assert!(!glob_matches("*_planks", "oak_log"));
        assert!(glob_matches("raw_*", "raw_iron"));
        assert!(glob_matches("*_ore", "deepslate_iron_ore"));
        assert!(glob_matches("*iron*", "deepslate_iron_ore"));
        assert!(glob_matches("stick", "stick"));
        assert!(!glob_matches("stick", "sticky_piston"));
        assert!(!glob_matches("a*a", "a"));
    }

    #[test]
    fn any_of_accepts_each_alternative() {
        let pickaxe = ItemPattern::AnyOf(vec!["stone_pickaxe".into(), "iron_pickaxe".into()]);
        assert!(pickaxe.matches("iron_pickaxe"));
        assert!(!pickaxe.matches("wooden_pickaxe"));
        assert_eq!(pickaxe.to_string(), "stone_pickaxe or iron_pickaxe");
    }
}
