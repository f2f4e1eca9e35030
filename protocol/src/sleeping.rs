//! Beds: whether the bot lies in one, and getting out (lying down is a right-click on the bed,
//! `using`).

use azalea::core::entity_id::MinecraftEntityId;
use azalea::entity::metadata::SleepingPos;
use azalea::protocol::packets::game::ServerboundPlayerCommand;
use azalea::protocol::packets::game::s_player_command;

use crate::{Bot, ProtocolError};

impl Bot {
    /// Whether the server has the bot lying in a bed (its sleeping position is set).
    pub fn is_sleeping(&self) -> Result<bool, ProtocolError> {
        self.ensure_connected()?;
        Ok(self
            .client
            .get_component::<SleepingPos>()
            .is_some_and(|bed| bed.0.is_some()))
    }

    /// Gets out of bed (Mineflayer's `wake`).
    pub async fn wake(&self) -> Result<(), ProtocolError> {
        let id = MinecraftEntityId(self.entity_id()?);
        self.client.write_packet(ServerboundPlayerCommand {
            id,
            action: s_player_command::Action::StopSleeping,
            data: 0,
        });
        self.wait_ticks(1).await
    }
}
