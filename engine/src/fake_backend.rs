//! An in-memory bot for engine tests and benchmarks: a few blocks, an inventory, a position.
//! It is no proof that a skill works in Minecraft; the end-to-end tests are.

use std::collections::HashMap;
use std::sync::Mutex;

use async_trait::async_trait;
use protocol::{BlockInfo, BlockPos, BlockRef, Goal, ItemSlot, ProtocolError, Vec3};

use crate::BotBackend;

#[derive(Default)]
struct FakeWorld {
    position: Vec3,
    blocks: HashMap<BlockPos, String>,
    items: Vec<ItemSlot>,
    said: Vec<String>,
    stops: usize,
}

/// A bot whose world is a map of named blocks; digging a block adds it to the inventory.
#[derive(Default)]
pub struct FakeBot {
    world: Mutex<FakeWorld>,
}

impl FakeBot {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn set_block(&self, pos: BlockPos, name: &str) {
        self.world.lock().unwrap().blocks.insert(pos, name.to_string());
    }

    /// Everything sent through `chat`, commands included.
    pub fn said(&self) -> Vec<String> {
        self.world.lock().unwrap().said.clone()
    }

    /// How often the engine asked the bot to stop what it was doing.
    pub fn stops(&self) -> usize {
        self.world.lock().unwrap().stops
    }
}

#[async_trait]
impl BotBackend for FakeBot {
    fn position(&self) -> Result<Vec3, ProtocolError> {
        Ok(self.world.lock().unwrap().position)
    }

    fn inventory(&self) -> Result<Vec<ItemSlot>, ProtocolError> {
        Ok(self.world.lock().unwrap().items.clone())
    }

    fn block_at(&self, pos: BlockPos) -> Result<Option<BlockInfo>, ProtocolError> {
        let world = self.world.lock().unwrap();
        let name = world.blocks.get(&pos).cloned().unwrap_or_else(|| "air".to_string());
        let id = protocol::registry::registry().block(&name).map(|block| block.id).unwrap_or_default();
        Ok(Some(BlockInfo { name, id, state_id: 0 }))
    }

    fn find_blocks(
        &self,
        matching: &[BlockRef],
        max_distance: f64,
        count: usize,
    ) -> Result<Vec<BlockPos>, ProtocolError> {
        let world = self.world.lock().unwrap();
        let mut found: Vec<(f64, BlockPos)> = world
            .blocks
            .iter()
            .filter(|(_, name)| matching.iter().any(|m| matches!(m, BlockRef::Name(n) if n == *name)))
            .map(|(pos, _)| (pos.center().distance_to(world.position), *pos))
            .filter(|(distance, _)| *distance <= max_distance)
            .collect();
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(found.into_iter().take(count).map(|(_, pos)| pos).collect())
    }

    fn chat(&self, message: &str) -> Result<(), ProtocolError> {
        self.world.lock().unwrap().said.push(message.to_string());
        Ok(())
    }

    async fn dig(&self, pos: BlockPos) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        let Some(name) = world.blocks.remove(&pos) else {
            return Err(ProtocolError::Dig { pos, block: "air".into(), reason: "there is no block there".into() });
        };
        let next_slot = 36 + world.items.len() as u16;
        match world.items.iter_mut().find(|item| item.name == name) {
            Some(item) => item.count += 1,
            None => {
                let id = protocol::registry::registry().item(&name).map(|item| item.id).unwrap_or_default();
                world.items.push(ItemSlot { slot: next_slot, name, id, count: 1 })
            }
        }
        Ok(())
    }

    async fn goto(&self, goal: Goal) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        world.position = match goal {
            Goal::Block { x, y, z } | Goal::Near { x, y, z, .. } | Goal::GetToBlock { x, y, z } => {
                BlockPos::new(x, y, z).center()
            }
            other => return Err(ProtocolError::NoPath { goal: other.to_string(), reason: "the fake bot only walks to blocks".into() }),
        };
        Ok(())
    }

    async fn wait_ticks(&self, ticks: u32) -> Result<(), ProtocolError> {
        if ticks == 0 {
            return Ok(()); // no timer round: lets benchmarks time the op itself
        }
        tokio::time::sleep(std::time::Duration::from_millis(50) * ticks).await;
        Ok(())
    }

    fn stop_actions(&self) {
        self.world.lock().unwrap().stops += 1;
    }
}
