//! Walking toward goals (`bot.pathfinder`).

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use async_trait::async_trait;
use deno_core::{OpState, op2};
use deno_error::JsErrorBox;
use protocol::{Bot, Goal, Movements, ProtocolError};

use super::{backend, cancellable};

/// How long one walk may take when the skill's own limit is longer.
const WALK_LIMIT: Duration = Duration::from_secs(120);

/// What this capability needs of the bot.
#[async_trait]
pub trait Backend: Send + Sync {
    async fn goto(&self, goal: Goal, movements: Movements) -> Result<(), ProtocolError>;
    /// Whether the pathfinder is computing or following a path.
    fn is_moving(&self) -> bool;
    /// Stops walking (and forgets the goal).
    fn stop_moving(&self);
}

#[async_trait]
impl Backend for Bot {
    async fn goto(&self, goal: Goal, movements: Movements) -> Result<(), ProtocolError> {
        Bot::goto(self, &goal, &movements, WALK_LIMIT).await
    }
    fn is_moving(&self) -> bool {
        Bot::is_moving(self)
    }
    fn stop_moving(&self) {
        Bot::stop_moving(self)
    }
}

#[op2]
pub(crate) async fn op_odyssey_goto(
    state: Rc<RefCell<OpState>>,
    #[serde] goal: Goal,
    #[serde] movements: Movements,
) -> Result<(), JsErrorBox> {
    let bot = backend(&state.borrow());
    cancellable(&state, bot.goto(goal, movements)).await
}

#[op2(fast)]
pub(crate) fn op_odyssey_is_moving(state: &mut OpState) -> bool {
    backend(state).is_moving()
}

#[op2(fast)]
pub(crate) fn op_odyssey_stop_moving(state: &mut OpState) {
    backend(state).stop_moving();
}
