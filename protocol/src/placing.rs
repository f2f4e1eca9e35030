//! Placing the held block against a face of another block.

use azalea::core::direction::Direction;
use azalea::interact::BlockStatePredictionHandler;
use azalea::protocol::packets::game::s_interact::InteractionHand;
use azalea::protocol::packets::game::s_use_item_on::BlockHit;
use azalea::protocol::packets::game::{ServerboundSwing, ServerboundUseItemOn};
use serde::{Deserialize, Serialize};

use crate::world::to_azalea;
use crate::{BlockPos, Bot, ProtocolError, Vec3};

/// Blocks a placed block may replace.
const REPLACEABLE: &[&str] = &[
    "air",
    "cave_air",
    "void_air",
    "water",
    "lava",
    "short_grass",
    "tall_grass",
    "snow",
];

/// A face of a block, as Mineflayer's face vectors name them (`new Vec3(0, 1, 0)` is Up).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Face {
    Down,
    Up,
    North,
    South,
    West,
    East,
}

impl Face {
    /// The step from a block to its neighbour on this face.
    pub fn offset(self) -> (i32, i32, i32) {
        match self {
            Face::Down => (0, -1, 0),
            Face::Up => (0, 1, 0),
            Face::North => (0, 0, -1),
            Face::South => (0, 0, 1),
            Face::West => (-1, 0, 0),
            Face::East => (1, 0, 0),
        }
    }

    fn direction(self) -> Direction {
        match self {
            Face::Down => Direction::Down,
            Face::Up => Direction::Up,
            Face::North => Direction::North,
            Face::South => Direction::South,
            Face::West => Direction::West,
            Face::East => Direction::East,
        }
    }
}

impl Bot {
    /// Places the held block against `face` of the block at `against`; the new block goes in
    /// the cell on that side. Returns that cell once the server shows the block there.
    pub async fn place_block(
        &self,
        against: BlockPos,
        face: Face,
    ) -> Result<BlockPos, ProtocolError> {
        let (dx, dy, dz) = face.offset();
        let target = BlockPos::new(against.x + dx, against.y + dy, against.z + dz);
        let fail = |reason: String| ProtocolError::Place {
            pos: target,
            reason,
        };
        let held = self.client.get_held_item();
        if held.is_empty() {
            return Err(fail("the bot holds nothing".into()));
        }
        let reference = self
            .block_at(against)?
            .ok_or(ProtocolError::ChunkNotLoaded(against))?;
        if REPLACEABLE.contains(&reference.name.as_str()) {
            return Err(fail(format!(
                "there is only {} at {against} to place against",
                reference.name
            )));
        }
        let occupant = self
            .block_at(target)?
            .ok_or(ProtocolError::ChunkNotLoaded(target))?;
        if !REPLACEABLE.contains(&occupant.name.as_str()) {
            return Err(fail(format!("{} is already there", occupant.name)));
        }

        self.use_item_on(against, face).await?;
        let placed = self
            .until_server_shows(|| {
                Ok(self
                    .block_at(target)?
                    .filter(|block| !REPLACEABLE.contains(&block.name.as_str())))
            })
            .await?;
        placed.map(|_| target).ok_or_else(|| {
            fail(format!(
                "the server did not place {} there",
                crate::inventory::bare_name(held.kind().to_str())
            ))
        })
    }

    /// Right-clicks `face` of the block at `against` with the held item, looking at it first:
    /// what placing a block and using a block (a crafting table, a door) both send.
    pub(crate) async fn use_item_on(
        &self,
        against: BlockPos,
        face: Face,
    ) -> Result<(), ProtocolError> {
        let (dx, dy, dz) = face.offset();
        let centre = against.center();
        let hit = Vec3 {
            x: centre.x + dx as f64 * 0.5,
            y: centre.y + dy as f64 * 0.5,
            z: centre.z + dz as f64 * 0.5,
        };
        self.look_at(hit).await?;
        let seq = self.next_sequence()?;
        self.client.write_packet(ServerboundUseItemOn {
            hand: InteractionHand::MainHand,
            block_hit: BlockHit {
                block_pos: to_azalea(against),
                direction: face.direction(),
                location: azalea::Vec3::new(hit.x, hit.y, hit.z),
                inside: false,
                world_border: false,
            },
            seq,
        });
        self.client.write_packet(ServerboundSwing {
            hand: InteractionHand::MainHand,
        });
        Ok(())
    }

    /// The next block-interaction sequence number, as the server expects them in order.
    pub(crate) fn next_sequence(&self) -> Result<u32, ProtocolError> {
        self.client
            .try_query_self::<&mut BlockStatePredictionHandler, _>(|mut handler| {
                handler.start_predicting()
            })
            .map_err(|_| self.lost("the bot cannot interact"))
    }
}
