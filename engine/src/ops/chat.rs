//! Chat and commands (`bot.chat`).

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, ProtocolError};

use super::{backend, js_error, RunScope};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    /// A chat message, or a command when it starts with `/`.
    fn chat(&self, message: &str) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    fn chat(&self, message: &str) -> Result<(), ProtocolError> {
        Bot::chat(self, message)
    }
}

#[op2(fast)]
pub(crate) fn op_odyssey_chat(state: &mut OpState, #[string] message: &str) -> Result<(), JsErrorBox> {
    backend(state).chat(message).map_err(js_error)?;
    state
        .borrow_mut::<RunScope>()
        .chat
        .push(message.to_string());
    Ok(())
}
