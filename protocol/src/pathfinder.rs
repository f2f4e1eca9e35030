//! Walking with azalea's pathfinder, toward goals shaped like mineflayer-pathfinder's.

use std::time::{Duration, Instant};

use azalea::pathfinder::goals::{
    self, AndGoals, BlockPosGoal, OrGoals, RadiusGoal, ReachBlockPosGoal, XZGoal, YGoal,
};
use azalea::pathfinder::{Pathfinder, PathfinderClientExt, PathfinderOpts};
use serde::{Deserialize, Serialize};

use crate::world::to_azalea;
use crate::{BlockPos, Bot, ProtocolError};

/// How the pathfinder may move: mineflayer-pathfinder's Movements, as far as azalea's
/// pathfinder has the same choices.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Movements {
    /// Whether paths may go through blocks the bot digs on the way.
    pub can_dig: bool,
}

impl Default for Movements {
    fn default() -> Self {
        Movements { can_dig: true }
    }
}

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
    /// Within reach of the block, to look at and use it.
    LookAtBlock { x: i32, y: i32, z: i32 },
    /// Within reach of the cell, standing outside it, to place a block there.
    PlaceBlock { x: i32, y: i32, z: i32 },
    /// Anywhere the inner goal is not met.
    Invert { goal: Box<Goal> },
    /// Any one of the goals.
    CompositeAny { goals: Vec<Goal> },
    /// All of the goals at once.
    CompositeAll { goals: Vec<Goal> },
}

impl std::fmt::Display for Goal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Goal::Block { x, y, z } => write!(f, "block ({x}, {y}, {z})"),
            Goal::Near { x, y, z, range } => write!(f, "within {range} of ({x}, {y}, {z})"),
            Goal::XZ { x, z } => write!(f, "column ({x}, {z})"),
            Goal::NearXZ { x, z, range } => write!(f, "within {range} of column ({x}, {z})"),
            Goal::Y { y } => write!(f, "height {y}"),
            Goal::GetToBlock { x, y, z } => write!(f, "next to block ({x}, {y}, {z})"),
            Goal::LookAtBlock { x, y, z } => write!(f, "reach of block ({x}, {y}, {z})"),
            Goal::PlaceBlock { x, y, z } => write!(f, "a spot to place a block at ({x}, {y}, {z})"),
            Goal::Invert { goal } => write!(f, "away from {goal}"),
            Goal::CompositeAny { goals } => write!(f, "any of [{}]", list(goals)),
            Goal::CompositeAll { goals } => write!(f, "all of [{}]", list(goals)),
        }
    }
}

fn list(goals: &[Goal]) -> String {
    goals
        .iter()
        .map(Goal::to_string)
        .collect::<Vec<_>>()
        .join(", ")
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
        XZGoal {
            x: self.x,
            z: self.z,
        }
        .heuristic(n)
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

/// In reach of a cell without standing in it (feet or head): where a block can be placed.
#[derive(Debug)]
struct PlaceSpotGoal {
    reach: ReachBlockPosGoal,
    cell: azalea::BlockPos,
}

impl goals::Goal for PlaceSpotGoal {
    fn heuristic(&self, n: azalea::BlockPos) -> f32 {
        self.reach.heuristic(n)
    }
    fn success(&self, n: azalea::BlockPos) -> bool {
        n != self.cell && n.up(1) != self.cell && self.reach.success(n)
    }
}

/// Wherever the inner goal fails. A zero heuristic keeps the search exact: the nearest such
/// spot is found (a negated heuristic, as some pathfinders use, misleads A*).
#[derive(Debug)]
struct AwayGoal(std::sync::Arc<dyn goals::Goal>);

impl goals::Goal for AwayGoal {
    fn heuristic(&self, _: azalea::BlockPos) -> f32 {
        0.0
    }
    fn success(&self, n: azalea::BlockPos) -> bool {
        !self.0.success(n)
    }
}

/// How often arrival is checked: once a game tick.
const POLL: Duration = Duration::from_millis(50);

impl Bot {
    /// Walks to `goal`. Fails when the pathfinder finds no path or the bot has not arrived
    /// within `limit`; in both cases the bot stops where it is.
    pub async fn goto(
        &self,
        goal: &Goal,
        movements: &Movements,
        limit: Duration,
    ) -> Result<(), ProtocolError> {
        self.ensure_connected()?;
        let target = self.azalea_goal(goal)?;
        let opts = PathfinderOpts::new()
            .retry_on_no_path(false)
            .allow_mining(movements.can_dig);
        let started = Instant::now();
        let goto_id = self.goto_id();
        self.client
            .start_goto_with_opts(ArcGoal(target.clone()), opts);
        loop {
            tokio::time::sleep(POLL).await;
            self.ensure_connected()?;
            // The goto event is handled on the client's next update; until its id moves on,
            // "no goal" means "not started yet" (or already there).
            let started_search = self.goto_id() != goto_id;
            if self.client.is_goto_target_reached()
                && (started_search || started.elapsed() > POLL * 4)
            {
                break;
            }
            if started.elapsed() > limit {
                self.stop_moving();
                return Err(ProtocolError::Timeout {
                    action: format!("walking to {goal}"),
                    timeout: limit,
                });
            }
        }
        let feet = azalea::BlockPos::from(self.client.position());
        if target.success(feet) {
            Ok(())
        } else {
            let here = self.position()?;
            Err(ProtocolError::NoPath {
                goal: goal.to_string(),
                reason: format!(
                    "the pathfinder stopped at ({:.1}, {:.1}, {:.1})",
                    here.x, here.y, here.z
                ),
            })
        }
    }

    /// Stops walking now and forgets the goal (even while a path is still being computed).
    pub fn stop_moving(&self) {
        if !self.is_connected() {
            return;
        }
        self.client.force_stop_pathfinding();
        let _ = self
            .client
            .try_query_self::<&mut Pathfinder, _>(|mut pathfinder| {
                pathfinder.goal = None;
                pathfinder.opts = None;
                pathfinder.is_calculating = false;
            });
    }

    /// Whether the pathfinder is computing or following a path.
    pub fn is_moving(&self) -> bool {
        self.is_connected()
            && (self.client.is_executing_path() || self.client.is_calculating_path())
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
            Goal::LookAtBlock { x, y, z } => std::sync::Arc::new(ReachBlockPosGoal::new(
                block(x, y, z),
                self.shared_world()?.read().chunks.clone(),
            )),
            Goal::PlaceBlock { x, y, z } => {
                let reach = ReachBlockPosGoal::new(
                    block(x, y, z),
                    self.shared_world()?.read().chunks.clone(),
                );
                std::sync::Arc::new(PlaceSpotGoal {
                    reach,
                    cell: block(x, y, z),
                })
            }
            Goal::Invert { ref goal } => std::sync::Arc::new(AwayGoal(self.azalea_goal(goal)?)),
            Goal::CompositeAny { ref goals } => {
                std::sync::Arc::new(OrGoals(self.azalea_goals(goals)?))
            }
            Goal::CompositeAll { ref goals } => {
                std::sync::Arc::new(AndGoals(self.azalea_goals(goals)?))
            }
        })
    }

    fn azalea_goals(&self, goals: &[Goal]) -> Result<Vec<ArcGoal>, ProtocolError> {
        goals
            .iter()
            .map(|goal| self.azalea_goal(goal).map(ArcGoal))
            .collect()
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
