//! The bot itself: where it stands and looks, health, food, game mode (`bot.entity`, `bot.health`, `lookAt`).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, ProtocolError, SelfState, Vec3};

use super::{backend, cancellable, js_error};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    fn position(&self) -> Result<Vec3, ProtocolError>;
    fn state(&self) -> Result<SelfState, ProtocolError>;
    async fn look_at(&self, point: Vec3) -> Result<(), ProtocolError>;
    /// Yaw and pitch in Minecraft's degrees.
    async fn look(&self, yaw: f32, pitch: f32) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    fn position(&self) -> Result<Vec3, ProtocolError> {
        Bot::position(self)
    }
    fn state(&self) -> Result<SelfState, ProtocolError> {
        Bot::state(self)
    }
    async fn look_at(&self, point: Vec3) -> Result<(), ProtocolError> {
        Bot::look_at(self, point).await
    }
    async fn look(&self, yaw: f32, pitch: f32) -> Result<(), ProtocolError> {
        Bot::look(self, yaw, pitch).await
    }
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_position(state: &mut OpState) -> Result<Vec3, JsErrorBox> {
    backend(state).position().map_err(js_error)
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_state(state: &mut OpState) -> Result<SelfState, JsErrorBox> {
    backend(state).state().map_err(js_error)
}

#[op2]
pub(crate) async fn op_odyssey_look_at(
    state: Rc<RefCell<OpState>>,
    #[serde] point: Vec3,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.look_at(point)).await
}

#[op2]
pub(crate) async fn op_odyssey_look(
    state: Rc<RefCell<OpState>>,
    yaw: f32,
    pitch: f32,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.look(yaw, pitch)).await
}
