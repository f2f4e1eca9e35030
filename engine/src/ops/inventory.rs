//! The inventory's slots (`bot.inventory`).

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, ItemSlot, ProtocolError};

use super::{backend, js_error};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    fn inventory(&self) -> Result<Vec<ItemSlot>, ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    fn inventory(&self) -> Result<Vec<ItemSlot>, ProtocolError> {
        Bot::inventory(self)
    }
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_inventory(state: &mut OpState) -> Result<Vec<ItemSlot>, JsErrorBox> {
    backend(state).inventory().map_err(js_error)
}
