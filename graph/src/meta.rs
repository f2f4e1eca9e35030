//! The metadata a skill declares in `skill({ ... })`: plain data, read statically here and by
//! the JS side at load time. The format is written down in `skills-js/README.md`.

use serde::{Deserialize, Serialize};

use crate::ItemPattern;

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SkillMeta {
    #[serde(default)]
    pub description: String,
    #[serde(default)]
    pub category: Option<String>,
    /// Items the skill needs before it starts, each with the skill that provides it.
    #[serde(default)]
    pub requires: Vec<Requirement>,
    /// What one run of the skill leaves in the inventory.
    #[serde(default)]
    pub yields: Vec<Yield>,
    /// The skill's first argument after `bot` is how many times to do its work; the resolver
    /// passes the number of runs it needs and the consumed requirements scale with it.
    #[serde(default)]
    pub batch: bool,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Requirement {
    pub item: ItemPattern,
    #[serde(default = "one")]
    pub count: u32,
    /// The skill that provides the item; `None` when only the world or the player can.
    #[serde(default)]
    pub via: Option<String>,
    /// The skill uses the item and keeps it (a tool, a crafting table): one serves every run
    /// and every skill that needs it.
    #[serde(default)]
    pub keep: bool,
    /// One `count` serves this many runs (one coal smelts eight items).
    #[serde(default = "one")]
    pub per: u32,
}

impl Requirement {
    /// How many items `runs` runs of the skill need.
    pub fn amount(&self, runs: u32) -> u32 {
        if self.keep {
            self.count
        } else {
            self.count * runs.div_ceil(self.per.max(1))
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Yield {
    pub item: String,
    #[serde(default = "one")]
    pub count: u32,
}

impl Yield {
    /// Whether `item` is what this yields; the yield may be a glob (`*_log`).
    pub fn matches(&self, item: &str) -> bool {
        crate::item_pattern::glob_matches(&self.item, item)
    }
}

fn one() -> u32 {
    1
}
