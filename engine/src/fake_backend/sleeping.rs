//! The fake bot's sleeping (`crate::ops::sleeping`).

use async_trait::async_trait;
use protocol::ProtocolError;

use super::FakeBot;
use crate::ops::sleeping::Backend;

#[async_trait]
impl Backend for FakeBot {
    fn is_sleeping(&self) -> Result<bool, ProtocolError> {
        Ok(self.world.lock().unwrap().sleeping)
    }

    async fn wake(&self) -> Result<(), ProtocolError> {
        self.world.lock().unwrap().sleeping = false;
        Ok(())
    }
}
