//! Using items and blocks: right-click with the held item (eat, drink, fill a bucket, draw a
//! bow), release it, right-click a block.

use azalea::core::direction::Direction;
use azalea::core::entity_id::MinecraftEntityId;
use azalea::entity::LookDirection;
use azalea::entity::metadata::SleepingPos;
use azalea::protocol::packets::game::s_interact::InteractionHand;
use azalea::protocol::packets::game::s_player_action::Action;
use azalea::protocol::packets::game::s_player_command;
use azalea::protocol::packets::game::{
    ServerboundPlayerAction, ServerboundPlayerCommand, ServerboundPlayerInput, ServerboundUseItem,
};

use crate::{BlockPos, Bot, Face, ProtocolError};

impl Bot {
    /// Starts using the item in the main hand, or the off-hand (Mineflayer's `activateItem`).
    pub async fn activate_item(&self, off_hand: bool) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        let (y_rot, x_rot) = self
            .client
            .get_component::<LookDirection>()
            .map(|look| (look.y_rot(), look.x_rot()))
            .ok_or_else(|| self.lost("the bot has no look direction"))?;
        let seq = self.next_sequence()?;
        let hand = if off_hand {
            InteractionHand::OffHand
        } else {
            InteractionHand::MainHand
        };
        self.client.write_packet(ServerboundUseItem {
            hand,
            seq,
            y_rot,
            x_rot,
        });
        self.wait_ticks(1).await
    }

    /// Stops using the held item: releases a drawn bow, stops eating (`deactivateItem`).
    pub async fn deactivate_item(&self) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        self.client.write_packet(ServerboundPlayerAction {
            action: Action::ReleaseUseItem,
            pos: azalea::BlockPos::new(0, 0, 0),
            direction: Direction::Down,
            seq: 0,
        });
        self.wait_ticks(1).await
    }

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

    /// Right-clicks the top of the block at `pos` (`activateBlock`: opens it, flips it, ...).
    pub async fn activate_block(&self, pos: BlockPos) -> Result<(), ProtocolError> {
        self.block_at(pos)?
            .ok_or(ProtocolError::ChunkNotLoaded(pos))?;
        self.use_item_on(pos, Face::Up).await?;
        self.wait_ticks(1).await
    }
}
