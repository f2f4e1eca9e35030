//! `bot.registry`: minecraft-data's tables for 26.1, served an entry at a time from the host's one copy (`crate::registry`), and item and block ids by name. No bot is needed.

use deno_core::op2;
use deno_error::JsErrorBox;

/// `bot.registry`'s tables an entry at a time (`crate::registry`): the position of the entry
/// named or numbered `key` in `table`, or -1.
#[op2(fast)]
pub(crate) fn op_odyssey_registry_find(#[string] table: &str, by_name: bool, #[string] key: &str) -> i32 {
    crate::registry::find(table, by_name, key).map_or(-1, |position| position as i32)
}

/// The entry at `position` of `table`, as JSON.
#[op2]
#[string]
pub(crate) fn op_odyssey_registry_entry(#[string] table: &str, position: u32) -> Option<String> {
    crate::registry::entry(table, position as usize)
}

#[op2(fast)]
pub(crate) fn op_odyssey_registry_len(#[string] table: &str) -> u32 {
    crate::registry::len(table) as u32
}

/// The names or ids `Object.keys` lists for `table`.
#[op2]
#[serde]
pub(crate) fn op_odyssey_registry_keys(#[string] table: &str, by_name: bool) -> Vec<String> {
    crate::registry::keys(table, by_name)
}

/// A field of the registry, or (with a `key` not empty) an entry of one of its object tables
/// (`recipes`), as JSON.
#[op2]
#[string]
pub(crate) fn op_odyssey_registry_part(#[string] section: &str, #[string] key: &str) -> String {
    crate::registry::part(section, Some(key).filter(|key| !key.is_empty()))
}

/// An item's id by name (aliases included); an unknown name is an error naming the closest.
#[op2(fast)]
pub(crate) fn op_odyssey_item_id(#[string] name: &str) -> Result<u32, JsErrorBox> {
    protocol::registry::registry()
        .item(name)
        .map(|item| item.id)
        .map_err(|err| JsErrorBox::type_error(err.to_string()))
}

#[op2(fast)]
pub(crate) fn op_odyssey_block_id(#[string] name: &str) -> Result<u32, JsErrorBox> {
    protocol::registry::registry()
        .block(name)
        .map(|block| block.id)
        .map_err(|err| JsErrorBox::type_error(err.to_string()))
}
