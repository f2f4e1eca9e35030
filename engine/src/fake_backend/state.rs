//! The fake bot's state (`crate::ops::state`).

use async_trait::async_trait;
use protocol::{ProtocolError, SelfState, Vec3};

use super::{EYE_HEIGHT, FakeBot};
use crate::ops::state::Backend;

#[async_trait]
impl Backend for FakeBot {
    fn position(&self) -> Result<Vec3, ProtocolError> {
        Ok(self.world.lock().unwrap().position)
    }

    fn state(&self) -> Result<SelfState, ProtocolError> {
        let world = self.world.lock().unwrap();
        Ok(SelfState {
            entity_id: 1,
            username: "fake".into(),
            position: world.position,
            velocity: Vec3::default(),
            yaw: world.yaw,
            pitch: world.pitch,
            on_ground: true,
            health: 20.0,
            food: world.food,
            food_saturation: 5.0,
            oxygen: 300,
            game_mode: "survival",
            quick_bar_slot: world.selected,
        })
    }

    async fn look_at(&self, point: Vec3) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        let (dx, dz) = (point.x - world.position.x, point.z - world.position.z);
        let dy = point.y - (world.position.y + EYE_HEIGHT);
        world.yaw = (-dx.atan2(dz)).to_degrees() as f32;
        world.pitch = (-dy.atan2(dx.hypot(dz))).to_degrees() as f32;
        Ok(())
    }

    async fn look(&self, yaw: f32, pitch: f32) -> Result<(), ProtocolError> {
        let mut world = self.world.lock().unwrap();
        (world.yaw, world.pitch) = (yaw, pitch);
        Ok(())
    }
}
