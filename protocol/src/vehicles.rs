//! Riding: steering the vehicle the bot sits in and getting off (Mineflayer's `moveVehicle`,
//! `dismount`); getting in is a right-click on the entity (`entities`).

use azalea::protocol::packets::game::ServerboundPlayerInput;

use crate::{Bot, ProtocolError};

impl Bot {
    /// Steers the vehicle ridden for a tick, as one input packet (Mineflayer's `moveVehicle`):
    /// `left` and `forward` from -1 to 1, their sign giving the key pressed.
    pub async fn steer_vehicle(&self, left: f32, forward: f32) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        self.client.write_packet(ServerboundPlayerInput {
            forward: forward > 0.0,
            backward: forward < 0.0,
            left: left > 0.0,
            right: left < 0.0,
            ..Default::default()
        });
        self.wait_ticks(1).await
    }

    /// Gets off the vehicle ridden: 26.1 has no packet of its own for it; the sneak input does it.
    pub async fn dismount(&self) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        self.client.write_packet(ServerboundPlayerInput {
            shift: true,
            ..Default::default()
        });
        self.wait_ticks(1).await
    }
}
