//! The player's inventory window.

use azalea::entity::inventory::Inventory;
use azalea::registry::Registry;

use crate::{Bot, ItemSlot, ProtocolError};

impl Bot {
    /// The occupied slots of the player's inventory window, in Mineflayer's slot numbering
    /// (which is the protocol's numbering of that window).
    pub fn inventory(&self) -> Result<Vec<ItemSlot>, ProtocolError> {
        self.ensure_connected()?;
        let menu = self
            .client
            .get_component::<Inventory>()
            .map(|inventory| inventory.inventory_menu.clone())
            .ok_or_else(|| self.lost("the bot has no inventory"))?;
        Ok(menu
            .slots()
            .iter()
            .enumerate()
            .filter(|(_, stack)| stack.is_present())
            .map(|(slot, stack)| {
                ItemSlot::new(
                    slot as u16,
                    stack.kind().to_u32(),
                    stack.count().max(0) as u32,
                )
            })
            .collect())
    }
}

/// `minecraft:oak_log` -> `oak_log`.
pub(crate) fn bare_name(name: &str) -> &str {
    name.strip_prefix("minecraft:").unwrap_or(name)
}

/// An item's registry name by id, or the id itself when unknown.
pub(crate) fn item_name(id: u32) -> String {
    crate::registry::registry()
        .item_by_id(id)
        .map(|item| item.name.clone())
        .unwrap_or_else(|| id.to_string())
}
