//! The fake bot's placing (`crate::ops::placing`).

use async_trait::async_trait;
use protocol::{BlockPos, Face, ProtocolError};

use super::FakeBot;
use crate::ops::placing::Backend;

#[async_trait]
impl Backend for FakeBot {
    async fn place_block(&self, against: BlockPos, face: Face) -> Result<BlockPos, ProtocolError> {
        let mut world = self.world.lock().unwrap();
        let (dx, dy, dz) = face.offset();
        let target = BlockPos::new(against.x + dx, against.y + dy, against.z + dz);
        let hand = 36 + world.selected as u16;
        let Some(held) = world.items.iter_mut().find(|item| item.slot == hand) else {
            return Err(ProtocolError::Place {
                pos: target,
                reason: "the bot holds nothing".into(),
            });
        };
        held.count -= 1;
        let name = held.name.clone();
        world.items.retain(|item| item.count > 0);
        world.blocks.insert(target, name);
        Ok(target)
    }
}
