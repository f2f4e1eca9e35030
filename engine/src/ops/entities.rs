//! Other entities in view and acting on them (`bot.entities`, `attack`, `activateEntity`).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, EntityInfo, ProtocolError};

use super::{backend, cancellable, js_error};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    fn entities(&self) -> Result<Vec<EntityInfo>, ProtocolError>;
    async fn attack(&self, entity_id: i32) -> Result<(), ProtocolError>;
    async fn interact(&self, entity_id: i32) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    fn entities(&self) -> Result<Vec<EntityInfo>, ProtocolError> {
        Bot::entities(self)
    }
    async fn attack(&self, entity_id: i32) -> Result<(), ProtocolError> {
        Bot::attack(self, entity_id).await
    }
    async fn interact(&self, entity_id: i32) -> Result<(), ProtocolError> {
        Bot::interact(self, entity_id).await
    }
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_entities(state: &mut OpState) -> Result<Vec<EntityInfo>, JsErrorBox> {
    backend(state).entities().map_err(js_error)
}

#[op2]
pub(crate) async fn op_odyssey_attack(state: Rc<RefCell<OpState>>, entity_id: i32) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.attack(entity_id)).await
}

#[op2]
pub(crate) async fn op_odyssey_interact(
    state: Rc<RefCell<OpState>>,
    entity_id: i32,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.interact(entity_id)).await
}
