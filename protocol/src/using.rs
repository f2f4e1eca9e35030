//! Using items and blocks: right-click with the held item (eat, drink, fill a bucket, draw a
//! bow), release it, right-click a block (a bed too: `sleeping` tells whether the bot lies in it).

use azalea::core::direction::Direction;
use azalea::entity::LookDirection;
use azalea::protocol::packets::game::s_interact::InteractionHand;
use azalea::protocol::packets::game::s_player_action::Action;
use azalea::protocol::packets::game::{ServerboundPlayerAction, ServerboundUseItem};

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

    /// Right-clicks the top of the block at `pos` (`activateBlock`: opens it, flips it, ...).
    pub async fn activate_block(&self, pos: BlockPos) -> Result<(), ProtocolError> {
        self.block_at(pos)?
            .ok_or(ProtocolError::ChunkNotLoaded(pos))?;
        self.use_item_on(pos, Face::Up).await?;
        self.wait_ticks(1).await
    }
}
