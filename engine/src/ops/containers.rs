//! Chests and furnaces: opening one, what it holds, moving items in and out (`openContainer`, `withdraw`, `deposit`).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{BlockPos, Bot, ItemSlot, ProtocolError, ItemTransfer};

use super::{backend, cancellable, js_error};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    /// Opens the container at `pos`; returns its slot count.
    async fn open_container(&self, pos: BlockPos) -> Result<usize, ProtocolError>;
    /// What the open container holds.
    fn container_items(&self) -> Result<Vec<ItemSlot>, ProtocolError>;
    /// Moves items into or out of the open container; returns how many moved.
    async fn transfer(&self, transfer: ItemTransfer) -> Result<u32, ProtocolError>;
    /// The open window's data properties by id (a furnace's fuel and progress).
    fn window_data(&self) -> std::collections::HashMap<u16, u16>;
    fn close_window(&self);
}

#[async_trait]
impl Backend for Bot {
    async fn open_container(&self, pos: BlockPos) -> Result<usize, ProtocolError> {
        Bot::open_container(self, pos).await
    }
    fn container_items(&self) -> Result<Vec<ItemSlot>, ProtocolError> {
        Bot::container_items(self)
    }
    async fn transfer(&self, transfer: ItemTransfer) -> Result<u32, ProtocolError> {
        Bot::transfer(self, transfer).await
    }
    fn window_data(&self) -> std::collections::HashMap<u16, u16> {
        Bot::window_data(self)
    }
    fn close_window(&self) {
        Bot::close_window(self)
    }
}

#[op2]
pub(crate) async fn op_odyssey_open_container(
    state: Rc<RefCell<OpState>>,
    #[serde] pos: BlockPos,
) -> Result<u32, JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.open_container(pos))
        .await
        .map(|size| size as u32)
}

#[op2]
#[serde]
pub(crate) fn op_odyssey_container_items(state: &mut OpState) -> Result<Vec<ItemSlot>, JsErrorBox> {
    backend(state).container_items().map_err(js_error)
}

#[op2]
pub(crate) async fn op_odyssey_container_transfer(
    state: Rc<RefCell<OpState>>,
    #[serde] request: ItemTransfer,
) -> Result<u32, JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(
        &state,
        bot.transfer(request),
    )
    .await
}

#[op2(fast)]
pub(crate) fn op_odyssey_close_window(state: &mut OpState) {
    backend(state).close_window();
}

/// The open window's data properties as a list indexed by property id.
#[op2]
#[serde]
pub(crate) fn op_odyssey_window_data(state: &mut OpState) -> Vec<u16> {
    let data = backend(state).window_data();
    let len = data.keys().max().map_or(0, |last| *last as usize + 1);
    (0..len)
        .map(|id| data.get(&(id as u16)).copied().unwrap_or_default())
        .collect()
}
