//! The fake bot's using (`crate::ops::using`).

use async_trait::async_trait;
use protocol::registry::registry;
use protocol::{BlockPos, ItemSlot, ProtocolError};

use super::FakeBot;
use crate::ops::using::Backend;

#[async_trait]
impl Backend for FakeBot {
    /// Eats a food item held in the main hand: one less of it, food back to full. A fishing rod
    /// casts, and the next use reels in: a bobber (added by the test) that has a bite goes,
    /// leaving a cod in slot 9.
    async fn activate_item(&self, off_hand: bool) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        let hand = if off_hand {
            45
        } else {
            36 + world.selected as u16
        };
        let held = world
            .items
            .iter()
            .find(|item| item.slot == hand)
            .map(|item| item.name.clone())
            .unwrap_or_else(|| "nothing".into());
        world.uses.push(format!(
            "use {} {held}",
            if off_hand { "off" } else { "main" }
        ));
        let rod = registry().item("fishing_rod").expect("a known item").id;
        if world
            .items
            .iter()
            .any(|item| item.slot == hand && item.id == rod)
        {
            world.cast = !world.cast;
            if world.cast {
                return Ok(());
            }
            let before = world.entities.len();
            world.entities.retain(|entity| entity.biting != Some(true));
            if world.entities.len() < before {
                world.items.push(ItemSlot::new(
                    9,
                    registry().item("cod").expect("a known item").id,
                    1,
                ));
            }
            return Ok(());
        }
        if let Some(held) = world.items.iter_mut().find(|item| item.slot == hand) {
            held.count -= 1;
            world.items.retain(|item| item.count > 0);
            world.food = 20;
        }
        Ok(())
    }

    async fn deactivate_item(&self) -> Result<(), ProtocolError> {
        self.world.lock().unwrap().uses.push("release".into());
        Ok(())
    }

    async fn activate_block(&self, pos: BlockPos) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        world.activated.push(pos);
        let night = (12_542..=23_459).contains(&world.time_of_day);
        world.sleeping |= night
            && world
                .blocks
                .get(&pos)
                .is_some_and(|name| name.ends_with("_bed"));
        Ok(())
    }
}
