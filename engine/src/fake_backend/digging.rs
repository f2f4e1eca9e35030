//! The fake bot's digging (`crate::ops::digging`).

use async_trait::async_trait;
use protocol::registry::registry;
use protocol::{BlockPos, ItemSlot, ProtocolError};

use super::FakeBot;
use crate::ops::digging::Backend;

#[async_trait]
impl Backend for FakeBot {
    async fn dig(&self, pos: BlockPos) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        let Some(name) = world.blocks.remove(&pos) else {
            return Err(ProtocolError::Dig {
                pos,
                block: "air".into(),
                reason: "there is no block there".into(),
            });
        };
        let next_slot = 36 + world.items.len() as u16;
        match world.items.iter_mut().find(|item| item.name == name) {
            Some(item) => item.count += 1,
            None => {
                let id = registry()
                    .item(&name)
                    .map(|item| item.id)
                    .unwrap_or_default();
                world.items.push(ItemSlot::new(next_slot, id, 1))
            }
        }
        Ok(())
    }
}
