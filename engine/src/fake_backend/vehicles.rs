//! The fake bot's vehicles (`crate::ops::vehicles`).

use async_trait::async_trait;
use protocol::ProtocolError;

use super::FakeBot;
use crate::ops::vehicles::Backend;

#[async_trait]
impl Backend for FakeBot {
    async fn steer_vehicle(&self, left: f32, forward: f32) -> Result<(), ProtocolError> {
        self.world
            .lock()
            .unwrap()
            .vehicle_inputs
            .push(format!("steer {left} {forward}"));
        Ok(())
    }

    async fn dismount(&self) -> Result<(), ProtocolError> {
        self.world
            .lock()
            .unwrap()
            .vehicle_inputs
            .push("dismount".into());
        Ok(())
    }
}
