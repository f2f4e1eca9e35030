//! Holding and wearing (`bot.equip`, `bot.unequip`).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, Destination, ProtocolError};

use super::{backend, cancellable};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    /// Moves the item in player-window slot `from` to `destination`.
    async fn equip(&self, from: u16, destination: Destination) -> Result<(), ProtocolError>;
    async fn unequip(&self, destination: Destination) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    async fn equip(&self, from: u16, destination: Destination) -> Result<(), ProtocolError> {
        Bot::equip(self, from, destination).await
    }
    async fn unequip(&self, destination: Destination) -> Result<(), ProtocolError> {
        Bot::unequip(self, destination).await
    }
}

#[op2]
pub(crate) async fn op_odyssey_equip(
    state: Rc<RefCell<OpState>>,
    #[smi] from: u16,
    #[serde] destination: Destination,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.equip(from, destination)).await
}

#[op2]
pub(crate) async fn op_odyssey_unequip(
    state: Rc<RefCell<OpState>>,
    #[serde] destination: Destination,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.unequip(destination)).await
}
