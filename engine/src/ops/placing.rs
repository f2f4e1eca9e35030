//! Placing the held block (`bot.placeBlock`).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{BlockPos, Bot, Face, ProtocolError};

use super::{backend, cancellable};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    async fn place_block(&self, against: BlockPos, face: Face) -> Result<BlockPos, ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    async fn place_block(&self, against: BlockPos, face: Face) -> Result<BlockPos, ProtocolError> {
        Bot::place_block(self, against, face).await
    }
}

#[op2]
#[serde]
pub(crate) async fn op_odyssey_place_block(
    state: Rc<RefCell<OpState>>,
    #[serde] against: BlockPos,
    #[serde] face: Face,
) -> Result<BlockPos, JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.place_block(against, face)).await
}
