//! The fake bot's world (`crate::ops::world`).

use async_trait::async_trait;
use protocol::{BiomeInfo, BlockInfo, BlockPos, BlockRef, ProtocolError};

use super::{FakeBot, block_info};
use crate::ops::world::Backend;

#[async_trait]
impl Backend for FakeBot {
    fn block_at(&self, pos: BlockPos) -> Result<Option<BlockInfo>, ProtocolError> {
        let world = self.world.lock().unwrap();
        Ok(Some(block_info(
            world.blocks.get(&pos).map(String::as_str).unwrap_or("air"),
        )))
    }

    /// The fake world is all plains.
    fn biome_at(&self, _pos: BlockPos) -> Result<Option<BiomeInfo>, ProtocolError> {
        Ok(Some(BiomeInfo {
            id: 0,
            name: "plains".into(),
        }))
    }

    fn block_states_near(&self, max_distance: f64) -> Result<Vec<BlockInfo>, ProtocolError> {
        let world = self.world.lock().unwrap();
        let mut names: Vec<&str> = world
            .blocks
            .iter()
            .filter(|(pos, _)| pos.center().distance_to(world.position) <= max_distance + 16.0)
            .map(|(_, name)| name.as_str())
            .collect();
        names.sort();
        names.dedup();
        Ok(names.into_iter().map(block_info).collect())
    }

    fn find_blocks(
        &self,
        matching: &[BlockRef],
        max_distance: f64,
        count: usize,
    ) -> Result<Vec<BlockPos>, ProtocolError> {
        let world = self.world.lock().unwrap();
        let wanted = |name: &str| {
            let id = block_info(name).id;
            matching.iter().any(|m| match m {
                BlockRef::Name(n) => n == name,
                BlockRef::Id(i) | BlockRef::State { state: i } => *i == id,
            })
        };
        let mut found: Vec<(f64, BlockPos)> = world
            .blocks
            .iter()
            .filter(|(_, name)| wanted(name))
            .map(|(pos, _)| (pos.center().distance_to(world.position), *pos))
            .filter(|(distance, _)| *distance <= max_distance)
            .collect();
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(found.into_iter().take(count).map(|(_, pos)| pos).collect())
    }
}
