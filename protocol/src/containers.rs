//! Chests and other storage windows: open one, list it, move items in and out by clicks.

use azalea::container::ContainerHandle;
use azalea::registry::Registry;
use serde::{Deserialize, Serialize};

use crate::world::to_azalea;
use crate::{BlockPos, Bot, ItemSlot, ProtocolError};

/// Player slots every container window ends with (main inventory and hotbar).
const PLAYER_SLOTS: usize = 36;
/// Tries to open a container (each waits up to azalea's 5 s for the window).
const OPEN_ATTEMPTS: usize = 2;
/// Ticks between them.
const REOPEN_TICKS: u32 = 10;

/// The last contents seen of each container the bot opened, and which one is open now.
#[derive(Default)]
pub(crate) struct SeenContainers {
    open_at: Option<BlockPos>,
    contents: std::collections::BTreeMap<BlockPos, Vec<ItemSlot>>,
}

/// Which way items go.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Transfer {
    /// From the container into the inventory.
    Withdraw,
    /// From the inventory into the container.
    Deposit,
}

/// A `withdraw` or `deposit` of the open container: `count` of item `id` (all of it when
/// `None`), through container slot `slot` when given (a furnace's input or fuel), any slot
/// otherwise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub struct ItemTransfer {
    pub direction: Transfer,
    pub id: u32,
    pub count: Option<u32>,
    pub slot: Option<usize>,
}

impl Bot {
    /// Opens the container at `pos` (walk within reach first) and returns how many slots it has.
    pub async fn open_container(&self, pos: BlockPos) -> Result<usize, ProtocolError> {
        self.ensure_connected()?;
        self.close_window();
        // Asked once more before giving up: a window closed just before (the same chest,
        // reopened) can have the server's close arrive after the new open, and a loaded
        // server can let the first interaction pass.
        let mut handle = None;
        for attempt in 0..OPEN_ATTEMPTS {
            if attempt > 0 {
                self.wait_ticks(REOPEN_TICKS).await?;
            }
            handle = self.client.open_container_at(to_azalea(pos)).await;
            if handle.is_some() {
                break;
            }
        }
        let handle = handle.ok_or_else(|| {
            ProtocolError::Container(format!(
                "the container at {pos} did not open (is it within reach?)"
            ))
        })?;
        let size = handle
            .slots()
            .map(|slots| slots.len().saturating_sub(PLAYER_SLOTS))
            .unwrap_or_default();
        self.events
            .window_data
            .lock()
            .expect("window data lock")
            .clear();
        *self.open_window.lock().expect("window lock") = Some(handle);
        self.seen_containers
            .lock()
            .expect("seen containers lock")
            .open_at = Some(pos);
        self.remember_open_container();
        Ok(size)
    }

    /// What the open container holds, by container slot.
    pub fn container_items(&self) -> Result<Vec<ItemSlot>, ProtocolError> {
        let slots = self.open_window_slots()?;
        let size = slots.len() - PLAYER_SLOTS;
        Ok(slots[..size]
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

    /// The open window's data properties by id (a furnace: 0 fuel left, 1 fuel total,
    /// 2 cook progress, 3 cook total, in ticks).
    pub fn window_data(&self) -> std::collections::HashMap<u16, u16> {
        self.events
            .window_data
            .lock()
            .expect("window data lock")
            .clone()
    }

    /// Moves items between the open container and the inventory; returns how many moved.
    pub async fn transfer(&self, transfer: ItemTransfer) -> Result<u32, ProtocolError> {
        let ItemTransfer {
            direction,
            id,
            count,
            slot,
        } = transfer;
        let slots = self.open_window_slots()?;
        let size = slots.len() - PLAYER_SLOTS;
        let container = match slot {
            Some(slot) if slot < size => slot..slot + 1,
            Some(slot) => {
                return Err(ProtocolError::Container(format!(
                    "the container has no slot {slot}"
                )));
            }
            None => 0..size,
        };
        let (from, to) = match direction {
            Transfer::Withdraw => (container, size..slots.len()),
            Transfer::Deposit => (size..slots.len(), container),
        };
        // Shift-clicking lets the server choose the slot: only right for "anywhere".
        let exact = slot.is_some() && direction == Transfer::Deposit;
        let count_in =
            |range: &std::ops::Range<usize>, slots: &[azalea::inventory::ItemStack]| -> u32 {
                slots[range.clone()]
                    .iter()
                    .filter(|s| s.is_present() && s.kind().to_u32() == id)
                    .map(|s| s.count() as u32)
                    .sum()
            };
        let available = count_in(&from, &slots);
        let wanted = count.unwrap_or(available);
        if wanted > available {
            let name = crate::inventory::item_name(id);
            let place = if direction == Transfer::Withdraw {
                "the container"
            } else {
                "the inventory"
            };
            return Err(ProtocolError::Container(format!(
                "{place} holds {available} {name}, not {wanted}"
            )));
        }
        let target_before = count_in(&to, &slots);
        let window = self.window_handle()?;
        let mut left = wanted;
        while left > 0 {
            let slots = self.open_window_slots()?;
            let Some(source) = from
                .clone()
                .find(|&s| slots[s].is_present() && slots[s].kind().to_u32() == id)
            else {
                break;
            };
            let stack = slots[source].count() as u32;
            if stack <= left && !exact {
                window.shift_click(source);
                left -= stack;
            } else {
                let target = to
                    .clone()
                    .find(|&s| {
                        slots[s].is_present()
                            && slots[s].kind().to_u32() == id
                            && (slots[s].count() as u32) + left <= 64
                    })
                    .or_else(|| to.clone().find(|&s| !slots[s].is_present()))
                    .ok_or_else(|| ProtocolError::Container("there is no room for it".into()))?;
                let moved = left.min(stack);
                window.left_click(source);
                for _ in 0..moved {
                    window.right_click(target);
                }
                window.left_click(source);
                left -= moved;
            }
            self.wait_ticks(1).await?;
        }
        let moved = self
            .until_server_shows(|| {
                let moved = count_in(&to, &self.open_window_slots()?).saturating_sub(target_before);
                Ok((moved >= wanted).then_some(moved))
            })
            .await?;
        moved.ok_or_else(|| {
            ProtocolError::Container(format!(
                "the server did not move {wanted} {}",
                crate::inventory::item_name(id)
            ))
        })
    }

    /// What each container the bot has opened held when it last saw it open (its contents
    /// are known only from inside), by position.
    pub fn seen_containers(&self) -> std::collections::BTreeMap<BlockPos, Vec<ItemSlot>> {
        self.seen_containers
            .lock()
            .expect("seen containers lock")
            .contents
            .clone()
    }

    fn remember_open_container(&self) {
        let Ok(items) = self.container_items() else {
            return;
        };
        let mut seen = self.seen_containers.lock().expect("seen containers lock");
        if let Some(pos) = seen.open_at {
            seen.contents.insert(pos, items);
        }
    }

    /// Closes the open container window, if any.
    pub fn close_window(&self) {
        self.remember_open_container();
        self.seen_containers
            .lock()
            .expect("seen containers lock")
            .open_at = None;
        if let Some(handle) = self.open_window.lock().expect("window lock").take() {
            handle.close();
        }
    }

    fn window_handle(&self) -> Result<azalea::container::ContainerHandleRef, ProtocolError> {
        let guard = self.open_window.lock().expect("window lock");
        let handle: &ContainerHandle = guard
            .as_ref()
            .ok_or_else(|| ProtocolError::Container("no container is open".into()))?;
        Ok(azalea::container::ContainerHandleRef::new(
            handle.id(),
            self.client.clone(),
        ))
    }

    fn open_window_slots(&self) -> Result<Vec<azalea::inventory::ItemStack>, ProtocolError> {
        self.ensure_connected()?;
        let handle = self.window_handle()?;
        handle
            .slots()
            .ok_or_else(|| ProtocolError::Container("the container window was closed".into()))
    }
}
