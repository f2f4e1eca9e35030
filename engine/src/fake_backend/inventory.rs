//! The fake bot's inventory (`crate::ops::inventory`).

use async_trait::async_trait;
use protocol::{ItemSlot, ProtocolError};

use super::FakeBot;
use crate::ops::inventory::Backend;

#[async_trait]
impl Backend for FakeBot {
    fn inventory(&self) -> Result<Vec<ItemSlot>, ProtocolError> {
        Ok(self.world.lock().unwrap().items.clone())
    }
}
