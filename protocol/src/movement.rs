//! Walking with azalea's pathfinder, toward goals shaped like mineflayer-pathfinder's.

use std::time::{Duration, Instant};

use azalea::pathfinder::goals::{self, BlockPosGoal, RadiusGoal, XZGoal, YGoal};
use azalea::pathfinder::{Pathfinder, PathfinderClientExt, PathfinderOpts};
use serde::{Deserialize, Serialize};

use crate::world::to_azalea;
use crate::{BlockPos, Bot, ProtocolError};

/// Where to go; the tags are mineflayer-pathfinder's goal names in camel case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "camelCase")]
pub enum Goal {
    /// Feet in this block.
    Block { x: i32, y: i32, z: i32 },
    /// Within `range` blocks of this block.
    Near { x: i32, y: i32, z: i32, range: f32 },
    /// In this column, at any height.
    #[serde(rename = "xz")]
    XZ { x: i32, z: i32 },
    /// Within `range` blocks of this column, at any height.
    #[serde(rename = "nearXZ")]
    NearXZ { x: i32, z: i32, range: f32 },
    /// At this height.
    Y { y: i32 },
    /// Right next to this block (feet or head beside, above or below it), as
    /// mineflayer-pathfinder's GoalGetToBlock: in reach to dig or use it.
    GetToBlock { x: i32, y: i32, z: i32 },
}

impl std::fmt::Display for Goal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Goal::Block { x, y, z } => write!(f, "block ({x}, {y}, {z})"),
            Goal::Near { x, y, z, range } => write!(f, "within {range} of ({x}, {y}, {z})"),
            Goal::XZ { x, z } => write!(f, "column ({x}, {z})"),
            Goal::NearXZ { x, z, range } => write!(f, "within {range} of column ({x}, {z})"),
            Goal::Y { y } => write!(f, "height {y}"),
            Goal::GetToBlock { x, y, z } => write!(f, "reach of block ({x}, {y}, {z})"),
        }
    }
}

/// Within `range` of a column: mineflayer's GoalNearXZ, which azalea lacks.
#[derive(Debug)]
struct NearXZGoal {
    x: i32,
    z: i32,
    range: f32,
}

impl goals::Goal for NearXZGoal {
    fn heuristic(&self, n: azalea::BlockPos) -> f32 {
        XZGoal { x: self.x, z: self.z }.heuristic(n)
    }
    fn success(&self, n: azalea::BlockPos) -> bool {
        let (dx, dz) = ((n.x - self.x) as f32, (n.z - self.z) as f32);
        dx * dx + dz * dz <= self.range * self.range
    }
}

/// Feet or head in a cell sharing a face with the block: mineflayer's GoalGetToBlock.
#[derive(Debug)]
struct AdjacentGoal(azalea::BlockPos);

impl goals::Goal for AdjacentGoal {
    fn heuristic(&self, n: azalea::BlockPos) -> f32 {
        BlockPosGoal(self.0).heuristic(n)
    }
    fn success(&self, n: azalea::BlockPos) -> bool {
        let touches = |cell: azalea::BlockPos| {
            let d = cell - self.0;
            d.x.abs() + d.y.abs() + d.z.abs() == 1
        };
        touches(n) || touches(n.up(1))
    }
}

/// How often arrival is checked: once a game tick.
const POLL: Duration = Duration::from_millis(50);

impl Bot {
    /// Walks to `goal`. Fails when the pathfinder finds no path or the bot has not arrived
    /// within `limit`; in both cases the bot stops where it is.
    pub async fn goto(&self, goal: &Goal, limit: Duration) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        let target = self.azalea_goal(goal)?;
        let opts = PathfinderOpts::new().retry_on_no_path(false);
        let started = Instant::now();
        let goto_id = self.goto_id();
        self.client.start_goto_with_opts(ArcGoal(target.clone()), opts);
        loop {
            tokio::time::sleep(POLL).await;
            self.ensure_connected()?;
            // The goto event is handled on the client's next update; until its id moves on,
            // "no goal" means "not started yet" (or already there).
            let started_search = self.goto_id() != goto_id;
            if self.client.is_goto_target_reached() && (started_search || started.elapsed() > POLL * 4) {
                break;
            }
            if started.elapsed() > limit {
                self.stop_moving();
                return Err(ProtocolError::Timeout { action: format!("walking to {goal}"), timeout: limit });
            }
        }
        let feet = azalea::BlockPos::from(self.client.position());
        if target.success(feet) {
            Ok(())
        } else {
            let here = self.position()?;
            Err(ProtocolError::NoPath {
                goal: goal.to_string(),
                reason: format!("the pathfinder stopped at ({:.1}, {:.1}, {:.1})", here.x, here.y, here.z),
            })
        }
    }

    /// Stops walking now and forgets the goal (even while a path is still being computed).
    pub fn stop_moving(&self) {
        if !self.is_connected() {
            return;
        }
        self.client.force_stop_pathfinding();
        let _ = self.client.try_query_self::<&mut Pathfinder, _>(|mut pathfinder| {
            pathfinder.goal = None;
            pathfinder.opts = None;
            pathfinder.is_calculating = false;
        });
    }

    fn goto_id(&self) -> usize {
        self.client
            .get_component::<Pathfinder>()
            .map(|p| p.goto_id.load(std::sync::atomic::Ordering::SeqCst))
            .unwrap_or_default()
    }

    fn azalea_goal(&self, goal: &Goal) -> Result<std::sync::Arc<dyn goals::Goal>, ProtocolError> {
        self.ensure_connected()?;
        let block = |x, y, z| to_azalea(BlockPos::new(x, y, z));
        Ok(match *goal {
            Goal::Block { x, y, z } => std::sync::Arc::new(BlockPosGoal(block(x, y, z))),
            Goal::Near { x, y, z, range } => {
                std::sync::Arc::new(RadiusGoal::new(block(x, y, z).center(), range))
            }
            Goal::XZ { x, z } => std::sync::Arc::new(XZGoal { x, z }),
            Goal::NearXZ { x, z, range } => std::sync::Arc::new(NearXZGoal { x, z, range }),
            Goal::Y { y } => std::sync::Arc::new(YGoal { y }),
            Goal::GetToBlock { x, y, z } => std::sync::Arc::new(AdjacentGoal(block(x, y, z))),
        })
    }
}

/// Lets one goal be both handed to the pathfinder and checked on arrival.
#[derive(Debug)]
struct ArcGoal(std::sync::Arc<dyn goals::Goal>);

impl goals::Goal for ArcGoal {
    fn heuristic(&self, n: azalea::BlockPos) -> f32 {
        self.0.heuristic(n)
    }
    fn success(&self, n: azalea::BlockPos) -> bool {
        self.0.success(n)
    }
}
