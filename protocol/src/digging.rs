//! Breaking blocks.

use std::time::{Duration, Instant};

use azalea::mining::StopMiningBlockEvent;

use crate::world::to_azalea;
use crate::{BlockPos, Bot, ProtocolError};

/// How far from the eyes a survival player can break blocks (vanilla's block interaction
/// range, measured to the nearest point of the block).
const REACH: f64 = 4.5;
/// How often a dig's progress is checked: once a game tick.
const POLL: Duration = Duration::from_millis(50);
/// How long a dig may go without progress before the server is taken to have refused it.
const START_GRACE: Duration = Duration::from_millis(1500);
/// How often a dig azalea gave up on is started again before it counts as refused.
const MAX_RESTARTS: u32 = 3;

impl Bot {
    /// Digs the block at `pos` and waits until the server has removed it. Fails when the block
    /// is out of reach, is air already, is refused by the server, or takes longer than `limit`.
    pub async fn dig(&self, pos: BlockPos, limit: Duration) -> Result<(), ProtocolError> {
        let block = self
            .block_at(pos)?
            .ok_or(ProtocolError::ChunkNotLoaded(pos))?
            .name;
        let fail = |reason: String| ProtocolError::Dig {
            pos,
            block: block.clone(),
            reason,
        };
        if is_air(&block) {
            return Err(fail("there is no block there".into()));
        }
        let eyes = self.client.eye_position();
        let distance = distance_to_block(
            crate::Vec3 {
                x: eyes.x,
                y: eyes.y,
                z: eyes.z,
            },
            pos,
        );
        if distance > REACH {
            return Err(fail(format!(
                "it is {distance:.1} blocks away; reach is {REACH}"
            )));
        }

        // azalea mines what the crosshair meets, so aim at a face the bot can see: the centre
        // of a block in a wall niche is hidden behind the block above it.
        let aim = self.visible_face_center(
            pos,
            crate::Vec3 {
                x: eyes.x,
                y: eyes.y,
                z: eyes.z,
            },
        );
        let start = || {
            self.client.look_at(azalea::Vec3::new(aim.x, aim.y, aim.z));
            self.client.start_mining(to_azalea(pos));
        };
        start();
        let started = Instant::now();
        let mut since_start = Instant::now();
        let mut restarts = 0;
        loop {
            tokio::time::sleep(POLL).await;
            self.ensure_connected()?;
            match self.block_at(pos)? {
                Some(now) if is_air(&now.name) => return Ok(()),
                Some(now) if now.name != block => return Ok(()), // replaced: the dig is moot
                _ => {}
            }
            if started.elapsed() > limit {
                self.stop_digging();
                return Err(ProtocolError::Timeout {
                    action: format!("digging {block} at {pos}"),
                    timeout: limit,
                });
            }
            if !self.client.is_mining() && since_start.elapsed() > START_GRACE {
                // azalea gives a dig up when the held item changes (an item picked up into an
                // empty hand) or the look moves; a player would keep the button down.
                if restarts == MAX_RESTARTS {
                    return Err(fail(
                        "the server did not break it (out of reach, protected, or wrong game mode)"
                            .into(),
                    ));
                }
                restarts += 1;
                start();
                since_start = Instant::now();
            }
        }
    }

    /// The centre of the nearest face of the block at `pos` that faces `eyes` and opens onto
    /// air; the block's centre when none does.
    fn visible_face_center(&self, pos: BlockPos, eyes: crate::Vec3) -> crate::Vec3 {
        const FACES: [(i32, i32, i32); 6] = [
            (0, 1, 0),
            (0, -1, 0),
            (1, 0, 0),
            (-1, 0, 0),
            (0, 0, 1),
            (0, 0, -1),
        ];
        let center = pos.center();
        FACES
            .iter()
            .map(|&(dx, dy, dz)| {
                let face = crate::Vec3 { x: center.x + dx as f64 * 0.5, y: center.y + dy as f64 * 0.5, z: center.z + dz as f64 * 0.5 };
                let toward = (eyes.x - face.x) * dx as f64 + (eyes.y - face.y) * dy as f64 + (eyes.z - face.z) * dz as f64;
                (face, toward, BlockPos::new(pos.x + dx, pos.y + dy, pos.z + dz))
            })
            .filter(|(_, toward, _)| *toward > 0.0)
            .filter(|(_, _, beside)| matches!(self.block_at(*beside), Ok(Some(block)) if is_air(&block.name) || block.name == "water"))
            .map(|(face, ..)| face)
            .min_by(|a, b| a.distance_to(eyes).total_cmp(&b.distance_to(eyes)))
            .unwrap_or(center)
    }

    /// Abandons a dig in progress.
    pub fn stop_digging(&self) {
        // azalea panics on a stop event when nothing is being mined.
        if self.is_connected() && self.client.is_mining() {
            self.client.ecs.write().write_message(StopMiningBlockEvent {
                entity: self.client.entity,
            });
        }
    }
}

fn is_air(name: &str) -> bool {
    matches!(name, "air" | "cave_air" | "void_air")
}

/// Distance from `point` to the nearest point of the block's cube.
fn distance_to_block(point: crate::Vec3, pos: BlockPos) -> f64 {
    let axis = |p: f64, min: i32| p - p.clamp(min as f64, min as f64 + 1.0);
    let (dx, dy, dz) = (
        axis(point.x, pos.x),
        axis(point.y, pos.y),
        axis(point.z, pos.z),
    );
    (dx * dx + dy * dy + dz * dz).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_is_measured_to_the_nearest_face() {
        let block = BlockPos::new(0, 0, 0);
        assert_eq!(
            distance_to_block(
                crate::Vec3 {
                    x: 0.5,
                    y: 0.5,
                    z: 0.5
                },
                block
            ),
            0.0
        );
        assert_eq!(
            distance_to_block(
                crate::Vec3 {
                    x: 3.0,
                    y: 0.5,
                    z: 0.5
                },
                block
            ),
            2.0
        );
        assert!(
            (distance_to_block(
                crate::Vec3 {
                    x: 2.0,
                    y: 2.0,
                    z: 0.5
                },
                block
            ) - 2f64.sqrt())
            .abs()
                < 1e-9
        );
    }
}
