//! Moving items between the inventory, the hand, the off-hand and the armour slots, with the
//! player window's own clicks (Mineflayer's `equip` and `unequip`).

use std::time::Duration;

use azalea::entity::inventory::Inventory;
use serde::{Deserialize, Serialize};

use crate::connection::CONFIRM_TICKS;
use crate::{Bot, ItemSlot, ProtocolError};

/// Where an item can be equipped: Mineflayer's destination names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Destination {
    Hand,
    OffHand,
    Head,
    Torso,
    Legs,
    Feet,
}

const HOTBAR: std::ops::RangeInclusive<u16> = 36..=44;
const STORAGE: std::ops::RangeInclusive<u16> = 9..=44;

impl Destination {
    /// The player-window slot of this destination; the hand's is the selected hotbar slot.
    pub fn slot(self, selected_hotbar: u8) -> u16 {
        match self {
            Destination::Hand => 36 + selected_hotbar as u16,
            Destination::OffHand => 45,
            Destination::Head => 5,
            Destination::Torso => 6,
            Destination::Legs => 7,
            Destination::Feet => 8,
        }
    }

    /// Whether an item of this name can be worn here.
    fn accepts(self, name: &str) -> bool {
        match self {
            Destination::Hand | Destination::OffHand => true,
            Destination::Head => {
                name.ends_with("_helmet")
                    || name.ends_with("_head")
                    || name.ends_with("_skull")
                    || name == "carved_pumpkin"
            }
            Destination::Torso => name.ends_with("_chestplate") || name == "elytra",
            Destination::Legs => name.ends_with("_leggings"),
            Destination::Feet => name.ends_with("_boots"),
        }
    }

    fn name(self) -> &'static str {
        match self {
            Destination::Hand => "hand",
            Destination::OffHand => "off-hand",
            Destination::Head => "head",
            Destination::Torso => "torso",
            Destination::Legs => "legs",
            Destination::Feet => "feet",
        }
    }
}

impl Bot {
    /// Equips the item in player-window slot `from` at `destination` and waits until the
    /// server shows it there.
    pub async fn equip(&self, from: u16, destination: Destination) -> Result<(), ProtocolError> {
        let item = self
            .slot_item(from)?
            .ok_or_else(|| equip_error(destination, format!("slot {from} is empty")))?;
        if !destination.accepts(&item.name) {
            return Err(equip_error(
                destination,
                format!("{} cannot be worn there", item.name),
            ));
        }
        let selected = self.client.selected_hotbar_slot();
        let target = destination.slot(selected);
        if from == target {
            return Ok(());
        }
        if destination == Destination::Hand && HOTBAR.contains(&from) {
            self.client.set_selected_hotbar_slot((from - 36) as u8);
            self.wait_ticks(1).await?;
        } else {
            self.move_slot(from, target)?;
        }
        self.confirm(destination, |slot| {
            slot.is_some_and(|held| held.name == item.name)
        })
        .await
    }

    /// Moves what is at `destination` into the first free inventory slot.
    pub async fn unequip(&self, destination: Destination) -> Result<(), ProtocolError> {
        let from = destination.slot(self.client.selected_hotbar_slot());
        if self.slot_item(from)?.is_none() {
            return Ok(());
        }
        let occupied: Vec<u16> = self.inventory()?.iter().map(|item| item.slot).collect();
        let free = STORAGE
            .clone()
            .find(|slot| *slot != from && !occupied.contains(slot))
            .ok_or_else(|| equip_error(destination, "the inventory is full".into()))?;
        self.move_slot(from, free)?;
        self.confirm(destination, |slot| slot.is_none()).await
    }

    /// The item in one player-window slot.
    pub fn slot_item(&self, slot: u16) -> Result<Option<ItemSlot>, ProtocolError> {
        Ok(self.inventory()?.into_iter().find(|item| item.slot == slot))
    }

    /// Picks the stack up and puts it down elsewhere (swapping with what is there, which goes
    /// back to where the stack came from).
    fn move_slot(&self, from: u16, to: u16) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        let window = self.client.get_inventory();
        if window.id() != 0 {
            return Err(ProtocolError::WindowOpen);
        }
        window.left_click(from as usize);
        window.left_click(to as usize);
        let carrying = self
            .client
            .get_component::<Inventory>()
            .is_some_and(|inventory| inventory.carried.is_present());
        if carrying {
            window.left_click(from as usize);
        }
        Ok(())
    }

    async fn confirm(
        &self,
        destination: Destination,
        done: impl Fn(Option<ItemSlot>) -> bool,
    ) -> Result<(), ProtocolError> {
        let shown = self
            .until_server_shows(|| {
                Ok(
                    done(self.slot_item(destination.slot(self.client.selected_hotbar_slot()))?)
                        .then_some(()),
                )
            })
            .await?;
        shown.ok_or_else(|| {
            equip_error(
                destination,
                format!(
                    "the server did not confirm within {:?}",
                    Duration::from_millis(50) * CONFIRM_TICKS
                ),
            )
        })
    }
}

fn equip_error(destination: Destination, reason: String) -> ProtocolError {
    ProtocolError::Equip {
        destination: destination.name(),
        reason,
    }
}
