//! The bot's own state: where it stands and looks, how healthy and fed it is, its game mode.

use azalea::entity::metadata::{AirSupply, Health};
use azalea::entity::{LookDirection, Physics, Position};
use azalea::local_player::{Hunger, LocalGameMode};
use serde::Serialize;

use crate::{Bot, ProtocolError, Vec3};

/// A snapshot of the bot itself, in the protocol's units (yaw and pitch in degrees as
/// Minecraft sends them; the JS side converts to Mineflayer's radians).
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SelfState {
    pub entity_id: i32,
    pub username: String,
    pub position: Vec3,
    pub velocity: Vec3,
    pub yaw: f32,
    pub pitch: f32,
    pub on_ground: bool,
    pub health: f32,
    pub food: u32,
    pub food_saturation: f32,
    /// Air supply in ticks (300 when not under water).
    pub oxygen: i32,
    pub game_mode: &'static str,
    /// The selected hotbar slot, 0-8.
    pub quick_bar_slot: u8,
}

impl Bot {
    /// The bot's feet position.
    pub fn position(&self) -> Result<Vec3, ProtocolError> {
        self.ensure_connected()?;
        let position = self
            .client
            .get_component::<Position>()
            .map(|position| **position)
            .ok_or_else(|| self.lost("the bot has no position"))?;
        Ok(Vec3 {
            x: position.x,
            y: position.y,
            z: position.z,
        })
    }

    pub fn state(&self) -> Result<SelfState, ProtocolError> {
        let position = self.position()?;
        let missing = |what| self.lost(format!("the bot has no {what}"));
        let client = &self.client;
        let (velocity, on_ground) = client
            .get_component::<Physics>()
            .map(|physics| (physics.velocity, physics.on_ground()))
            .ok_or_else(|| missing("physics"))?;
        let (yaw, pitch) = client
            .get_component::<LookDirection>()
            .map(|look| (look.y_rot(), look.x_rot()))
            .ok_or_else(|| missing("look direction"))?;
        let health = client
            .get_component::<Health>()
            .map(|health| **health)
            .unwrap_or(20.0);
        let (food, food_saturation) = client
            .get_component::<Hunger>()
            .map(|hunger| (hunger.food, hunger.saturation))
            .unwrap_or((20, 5.0));
        let oxygen = client
            .get_component::<AirSupply>()
            .map(|air| **air)
            .filter(|air| *air > 0)
            .unwrap_or(300);
        let game_mode = client
            .get_component::<LocalGameMode>()
            .map(|mode| mode.current.name())
            .unwrap_or("survival");
        Ok(SelfState {
            entity_id: self.entity_id()?,
            username: self.username().to_string(),
            position,
            velocity: Vec3 {
                x: velocity.x,
                y: velocity.y,
                z: velocity.z,
            },
            yaw,
            pitch,
            on_ground,
            health,
            food,
            // Some servers send NaN (flying-squid did); JSON has no NaN.
            food_saturation: if food_saturation.is_finite() {
                food_saturation
            } else {
                0.0
            },
            oxygen,
            game_mode,
            quick_bar_slot: client.selected_hotbar_slot(),
        })
    }

    /// Turns the head toward `point` (sent to the server on the next tick).
    pub async fn look_at(&self, point: Vec3) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        self.client
            .look_at(azalea::Vec3::new(point.x, point.y, point.z));
        self.wait_ticks(1).await
    }

    /// Sets yaw and pitch in degrees, as Minecraft counts them.
    pub async fn look(&self, yaw: f32, pitch: f32) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        self.client.set_direction(yaw, pitch.clamp(-90.0, 90.0));
        self.wait_ticks(1).await
    }
}
