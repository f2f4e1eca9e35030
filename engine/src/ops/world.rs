//! The blocks and biomes of loaded chunks (`blockAt`, `findBlocks`).

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{BiomeInfo, BlockInfo, BlockPos, BlockRef, Bot, ProtocolError};

use super::{backend, js_error};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    fn block_at(&self, pos: BlockPos) -> Result<Option<BlockInfo>, ProtocolError>;
    fn biome_at(&self, pos: BlockPos) -> Result<Option<BiomeInfo>, ProtocolError>;
    /// The distinct block states loaded within `max_distance` (for `matching` predicates).
    fn block_states_near(&self, max_distance: f64) -> Result<Vec<BlockInfo>, ProtocolError>;
    /// Loaded blocks matching any of `matching` within `max_distance`, nearest first.
    fn find_blocks(
        &self,
        matching: &[BlockRef],
        max_distance: f64,
        count: usize,
    ) -> Result<Vec<BlockPos>, ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    fn block_at(&self, pos: BlockPos) -> Result<Option<BlockInfo>, ProtocolError> {
        Bot::block_at(self, pos)
    }
    fn biome_at(&self, pos: BlockPos) -> Result<Option<BiomeInfo>, ProtocolError> {
        Bot::biome_at(self, pos)
    }
    fn block_states_near(&self, max_distance: f64) -> Result<Vec<BlockInfo>, ProtocolError> {
        Bot::block_states_near(self, max_distance)
    }
    fn find_blocks(
        &self,
        matching: &[BlockRef],
        max_distance: f64,
        count: usize,
    ) -> Result<Vec<BlockPos>, ProtocolError> {
        Bot::find_blocks(self, matching, max_distance, count)
    }
}

/// `bot.findBlocks` options, after the JS side has normalised `matching` to a list.
#[derive(serde::Deserialize)]
#[serde(rename_all = "camelCase")]
struct FindBlocksQuery {
    matching: Vec<BlockRef>,
    max_distance: f64,
    count: usize,
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_block_at(
    state: &mut OpState,
    #[serde] pos: BlockPos,
) -> Result<Option<BlockInfo>, JsErrorBox> {
    backend(state).block_at(pos).map_err(js_error)
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_find_blocks(
    state: &mut OpState,
    #[serde] query: FindBlocksQuery,
) -> Result<Vec<BlockPos>, JsErrorBox> {
    backend(state)
        .find_blocks(&query.matching, query.max_distance, query.count)
        .map_err(js_error)
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_block_states(
    state: &mut OpState,
    max_distance: f64,
) -> Result<Vec<BlockInfo>, JsErrorBox> {
    backend(state)
        .block_states_near(max_distance)
        .map_err(js_error)
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_biome_at(
    state: &mut OpState,
    #[serde] pos: BlockPos,
) -> Result<Option<BiomeInfo>, JsErrorBox> {
    backend(state).biome_at(pos).map_err(js_error)
}
