//! Crafting a recipe in the inventory or at a table (`bot.craft`).

use std::cell::RefCell;
use std::rc::Rc;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{BlockPos, Bot, CraftRecipe, ProtocolError};

use super::{backend, cancellable};

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    /// Crafts a recipe `times` times, at the crafting table at `table` or in the inventory grid.
    async fn craft(
        &self,
        recipe: CraftRecipe,
        times: u32,
        table: Option<BlockPos>,
    ) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    async fn craft(
        &self,
        recipe: CraftRecipe,
        times: u32,
        table: Option<BlockPos>,
    ) -> Result<(), ProtocolError> {
        Bot::craft(self, &recipe, times, table).await
    }
}

#[op2]
pub(crate) async fn op_odyssey_craft(
    state: Rc<RefCell<OpState>>,
    #[serde] recipe: CraftRecipe,
    times: u32,
    #[serde] table: Option<BlockPos>,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.craft(recipe, times, table)).await
}
