//! Using the held item and right-clicking blocks (`activateItem`, `consume`, `activateBlock`).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{BlockPos, Bot, ProtocolError};

use super::{backend, cancellable};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    /// Starts using the held item (eat, drink, draw a bow); `off_hand` picks the hand.
    async fn activate_item(&self, off_hand: bool) -> Result<(), ProtocolError>;
    async fn deactivate_item(&self) -> Result<(), ProtocolError>;
    /// Right-clicks a block.
    async fn activate_block(&self, pos: BlockPos) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    async fn activate_item(&self, off_hand: bool) -> Result<(), ProtocolError> {
        Bot::activate_item(self, off_hand).await
    }
    async fn deactivate_item(&self) -> Result<(), ProtocolError> {
        Bot::deactivate_item(self).await
    }
    async fn activate_block(&self, pos: BlockPos) -> Result<(), ProtocolError> {
        Bot::activate_block(self, pos).await
    }
}

#[op2]
pub(crate) async fn op_odyssey_activate_item(
    state: Rc<RefCell<OpState>>,
    off_hand: bool,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.activate_item(off_hand)).await
}

#[op2]
pub(crate) async fn op_odyssey_deactivate_item(state: Rc<RefCell<OpState>>) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.deactivate_item()).await
}

#[op2]
pub(crate) async fn op_odyssey_activate_block(
    state: Rc<RefCell<OpState>>,
    #[serde] pos: BlockPos,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.activate_block(pos)).await
}
