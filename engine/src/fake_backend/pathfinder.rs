//! The fake bot's pathfinder (`crate::ops::pathfinder`).

use async_trait::async_trait;
use protocol::{BlockPos, Goal, Movements, ProtocolError};

use super::FakeBot;
use crate::ops::pathfinder::Backend;

#[async_trait]
impl Backend for FakeBot {
    async fn goto(&self, goal: Goal, _movements: Movements) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        world.position = match goal {
            Goal::Block { x, y, z } | Goal::Near { x, y, z, .. } | Goal::GetToBlock { x, y, z } => {
                BlockPos::new(x, y, z).center()
            }
            other => {
                return Err(ProtocolError::NoPath {
                    goal: other.to_string(),
                    reason: "the fake bot only walks to blocks".into(),
                });
            }
        };
        Ok(())
    }

    fn is_moving(&self) -> bool {
        false // the fake bot arrives the moment it sets off
    }

    fn stop_moving(&self) {}
}
