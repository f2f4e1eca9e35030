//! The fake bot's time (`crate::ops::time`).

use async_trait::async_trait;
use protocol::{ProtocolError, WorldTime};

use super::FakeBot;
use crate::ops::time::Backend;

#[async_trait]
impl Backend for FakeBot {
    fn time(&self) -> Option<WorldTime> {
        Some(WorldTime {
            age: 24_000,
            time_of_day: self.world.lock().unwrap().time_of_day,
        })
    }

    async fn wait_ticks(&self, ticks: u32) -> Result<(), ProtocolError> {
        if ticks == 0 {
            return Ok(()); // no timer round: lets benchmarks time the op itself
        }
        tokio::time::sleep(std::time::Duration::from_millis(50) * ticks).await;
        Ok(())
    }
}
