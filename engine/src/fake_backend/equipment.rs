//! The fake bot's equipment (`crate::ops::equipment`).

use async_trait::async_trait;
use protocol::{Destination, ProtocolError};

use super::{FakeBot, free_slot};
use crate::ops::equipment::Backend;

#[async_trait]
impl Backend for FakeBot {
    async fn equip(&self, from: u16, destination: Destination) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        if destination == Destination::Hand && (36..=44).contains(&from) {
            world.selected = (from - 36) as u8;
            return Ok(());
        }
        let to = destination.slot(world.selected);
        for item in world.items.iter_mut() {
            if item.slot == from {
                item.slot = to;
            } else if item.slot == to {
                item.slot = from;
            }
        }
        Ok(())
    }

    async fn unequip(&self, destination: Destination) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        let from = destination.slot(world.selected);
        let free = free_slot(&world.items, 9);
        world
            .items
            .iter_mut()
            .filter(|item| item.slot == from)
            .for_each(|item| item.slot = free);
        Ok(())
    }
}
