//! The fake bot's events (`crate::ops::events`).

use async_trait::async_trait;
use protocol::{BotEvent, ProtocolError};

use super::FakeBot;
use crate::ops::events::Backend;

#[async_trait]
impl Backend for FakeBot {
    async fn next_events(&self) -> Result<Vec<BotEvent>, ProtocolError> {
        loop {
            let ready = self.event_ready.notified();
            let events = std::mem::take(&mut self.world.lock().unwrap().events);
            if !events.is_empty() {
                return Ok(events);
            }
            ready.await;
        }
    }

    fn discard_events(&self) {
        self.world.lock().unwrap().events.clear();
    }
}
