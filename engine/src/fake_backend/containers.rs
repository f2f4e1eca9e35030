//! The fake bot's containers (`crate::ops::containers`).

use std::collections::HashMap;

use async_trait::async_trait;
use protocol::{BlockPos, ItemSlot, ItemTransfer, ProtocolError, Transfer};

use super::{FakeBot, free_slot};
use crate::ops::containers::Backend;

#[async_trait]
impl Backend for FakeBot {
    async fn open_container(&self, pos: BlockPos) -> Result<usize, ProtocolError> {
        let mut world = self.world.lock().unwrap();
        world.containers.entry(pos).or_default();
        world.open = Some(pos);
        Ok(27)
    }

    fn container_items(&self) -> Result<Vec<ItemSlot>, ProtocolError> {
        let world = self.world.lock().unwrap();
        let open = world
            .open
            .ok_or_else(|| ProtocolError::Container("no container is open".into()))?;
        Ok(world.containers[&open].clone())
    }

    /// Moves whole items between two lists, as many as asked.
    async fn transfer(&self, transfer: ItemTransfer) -> Result<u32, ProtocolError> {
        let ItemTransfer {
            direction,
            id,
            count,
            slot,
        } = transfer;
        let mut guard = self.world.lock().unwrap();
        let world = &mut *guard;
        let open = world
            .open
            .ok_or_else(|| ProtocolError::Container("no container is open".into()))?;
        let chest = world.containers.get_mut(&open).expect("opened");
        let (from, to) = match direction {
            Transfer::Withdraw => (chest, &mut world.items),
            Transfer::Deposit => (&mut world.items, chest),
        };
        let available: u32 = from
            .iter()
            .filter(|item| item.id == id)
            .map(|item| item.count)
            .sum();
        let wanted = count.unwrap_or(available);
        if wanted > available {
            return Err(ProtocolError::Container(format!(
                "only {available} there, not {wanted}"
            )));
        }
        let mut left = wanted;
        for item in from.iter_mut().filter(|item| item.id == id) {
            let taken = left.min(item.count);
            item.count -= taken;
            left -= taken;
        }
        from.retain(|item| item.count > 0);
        let into_slot = |item: &ItemSlot| {
            direction == Transfer::Withdraw || slot.is_none_or(|s| item.slot as usize == s)
        };
        match to.iter_mut().find(|item| item.id == id && into_slot(item)) {
            Some(item) => item.count += wanted,
            None => {
                let first_free = if direction == Transfer::Withdraw {
                    9
                } else {
                    0
                };
                let free = free_slot(to, first_free);
                let target = match (direction, slot) {
                    (Transfer::Deposit, Some(slot)) => slot as u16,
                    _ => free,
                };
                to.push(ItemSlot::new(target, id, wanted));
            }
        }
        Ok(wanted)
    }

    fn window_data(&self) -> HashMap<u16, u16> {
        HashMap::new()
    }

    fn close_window(&self) {
        self.world.lock().unwrap().open = None;
    }
}
