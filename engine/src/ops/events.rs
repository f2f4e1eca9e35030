//! The bot's events for `bot.on`: the JS side pumps `next_events` while anyone listens.

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, BotEvent, ProtocolError};

use super::{backend, cancellable};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    /// Waits for at least one event and returns all that are queued.
    async fn next_events(&self) -> Result<Vec<BotEvent>, ProtocolError>;
    /// Drops queued events; called as each skill run starts.
    fn discard_events(&self);
}

#[async_trait]
impl Backend for Bot {
    async fn next_events(&self) -> Result<Vec<BotEvent>, ProtocolError> {
        Bot::next_events(self).await
    }
    fn discard_events(&self) {
        Bot::discard_events(self)
    }
}

/// Resolves with the next batch of bot events (the JS side pumps it while anyone listens).
#[op2]
#[serde]
pub(crate) async fn op_odyssey_next_events(state: Rc<RefCell<OpState>>) -> Result<Vec<BotEvent>, JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.next_events()).await
}
