//! Digging a block (`bot.dig`).

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{BlockPos, Bot, ProtocolError};

use super::{backend, cancellable};

/// How long one dig may take when the skill's own limit is longer.
const DIG_LIMIT: Duration = Duration::from_secs(60);

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    async fn dig(&self, pos: BlockPos) -> Result<(), ProtocolError>;
}

#[async_trait]
impl Backend for Bot {
    async fn dig(&self, pos: BlockPos) -> Result<(), ProtocolError> {
        Bot::dig(self, pos, DIG_LIMIT).await
    }
}

#[op2]
pub(crate) async fn op_odyssey_dig(
    state: Rc<RefCell<OpState>>,
    #[serde] pos: BlockPos,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.dig(pos)).await
}
