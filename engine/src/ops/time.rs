//! The world's clock (`bot.time`) and waiting for ticks (`bot.waitForTicks`).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, ProtocolError, WorldTime};

use super::{backend, cancellable};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    /// The world's clock, once the server has sent it.
    fn time(&self) -> Option<WorldTime>;
    async fn wait_ticks(&self, ticks: u32) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    fn time(&self) -> Option<WorldTime> {
        Bot::time(self)
    }
    async fn wait_ticks(&self, ticks: u32) -> Result<(), ProtocolError> {
        Bot::wait_ticks(self, ticks).await
    }
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_time(state: &mut OpState) -> Option<WorldTime> {
    backend(state).time()
}

#[op2]
pub(crate) async fn op_odyssey_wait_ticks(state: Rc<RefCell<OpState>>, ticks: u32) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.wait_ticks(ticks)).await
}
