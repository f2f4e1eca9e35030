//! The fake bot's chat (`crate::ops::chat`).

use async_trait::async_trait;
use protocol::ProtocolError;

use super::FakeBot;
use crate::ops::chat::Backend;

#[async_trait]
impl Backend for FakeBot {
    fn chat(&self, message: &str) -> Result<(), ProtocolError> {
        self.world.lock().unwrap().said.push(message.to_string());
        Ok(())
    }
}
