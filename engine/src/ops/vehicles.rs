//! Riding (`moveVehicle`, `dismount`).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, ProtocolError};

use super::{backend, cancellable};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    async fn steer_vehicle(&self, left: f32, forward: f32) -> Result<(), ProtocolError>;
    async fn dismount(&self) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    async fn steer_vehicle(&self, left: f32, forward: f32) -> Result<(), ProtocolError> {
        Bot::steer_vehicle(self, left, forward).await
    }
    async fn dismount(&self) -> Result<(), ProtocolError> {
        Bot::dismount(self).await
    }
}

#[op2]
pub(crate) async fn op_odyssey_steer_vehicle(
    state: Rc<RefCell<OpState>>,
    left: f32,
    forward: f32,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.steer_vehicle(left, forward)).await
}

#[op2]
pub(crate) async fn op_odyssey_dismount(state: Rc<RefCell<OpState>>) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.dismount()).await
}
