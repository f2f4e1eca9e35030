//! Beds (`bot.isSleeping`, `wake`; `sleep` is a right-click on the bed).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, ProtocolError};

use super::{backend, cancellable, js_error};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    fn is_sleeping(&self) -> Result<bool, ProtocolError>;
    async fn wake(&self) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    fn is_sleeping(&self) -> Result<bool, ProtocolError> {
        Bot::is_sleeping(self)
    }
    async fn wake(&self) -> Result<(), ProtocolError> {
        Bot::wake(self).await
    }
}

#[op2(fast)]
pub(crate) fn op_odyssey_is_sleeping(state: &mut OpState) -> Result<bool, JsErrorBox> {
    backend(state).is_sleeping().map_err(js_error)
}

#[op2]
pub(crate) async fn op_odyssey_wake(state: Rc<RefCell<OpState>>) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.wake()).await
}
