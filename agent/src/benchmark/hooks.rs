//! What the suites need of an agent run beyond its summary, taken through the loop's hooks
//! (`crate::play::Hooks`): a clean start on a shared server, the skills that test what the run
//! prepared (combat's arena and fight), what the bot had gathered after each iteration
//! (exploration's curves) and the blocks around it at the end (farming's proof).

use std::collections::BTreeSet;
use std::time::Duration;

use engine::{Engine, RunOutcome};

use super::exploration::Progress;
use crate::commands::exec::ExecError;
use crate::play::observation::Observation;
use crate::play::{Hooks, Iteration};

/// Skills run in order once the loop has ended; the first failure ends them.
pub type Finale = Vec<(String, Vec<serde_json::Value>)>;

#[derive(Default)]
pub struct RunHooks {
    /// Run `respawnAndClear` with these arguments first: a shared server keeps the last
    /// run's inventory.
    reset: Option<Vec<serde_json::Value>>,
    finale: Finale,
    /// How long each of the finale's skills may take.
    finale_limit: Duration,
    /// The finale's runs, in order.
    pub finale_runs: Vec<RunOutcome>,
    /// After each iteration whose skill ran.
    pub progress: Vec<Progress>,
    /// The blocks around the bot at the end.
    pub final_nearby_blocks: BTreeSet<String>,
    held_ever: BTreeSet<String>,
    crafted: BTreeSet<String>,
}

impl RunHooks {
    pub fn new(
        reset: Option<Vec<serde_json::Value>>,
        finale: Finale,
        finale_limit: Duration,
    ) -> RunHooks {
        RunHooks {
            reset,
            finale,
            finale_limit,
            ..RunHooks::default()
        }
    }
}

impl Hooks for RunHooks {
    async fn before_first(&mut self, engine: &Engine) -> Result<(), ExecError> {
        if let Some(args) = &self.reset {
            let reset = engine
                .run("respawnAndClear", args.clone(), Duration::from_secs(60))
                .await?;
            if let Some(error) = reset.error {
                tracing::warn!("respawnAndClear before the run: {}", error.message);
            }
        }
        Ok(())
    }

    fn after_iteration(&mut self, iteration: &Iteration<'_>) {
        self.held_ever
            .extend(iteration.after.inventory.keys().cloned());
        self.crafted.extend(
            iteration
                .outcome
                .chat
                .iter()
                .filter_map(|line| crafted_item(line)),
        );
        self.progress.push(Progress {
            iteration: iteration.number,
            distinct_items: self.held_ever.len(),
            crafted_items: self.crafted.len(),
            distance: iteration.travelled,
            recipes_unlocked: iteration.bot.recipes_unlocked(),
            advancements: iteration.bot.advancements_made().len(),
            seconds: iteration.seconds,
        });
    }

    async fn after_last(&mut self, engine: &Engine) -> Result<(), ExecError> {
        for (skill, args) in &self.finale {
            let outcome = engine.run(skill, args.clone(), self.finale_limit).await?;
            let failed = !outcome.success;
            self.finale_runs.push(outcome);
            if failed {
                break;
            }
        }
        Ok(())
    }

    fn ended(&mut self, last: Option<&Observation>) {
        if let Some(last) = last {
            self.final_nearby_blocks = last.voxels.clone();
        }
    }
}

/// The item of a skill's "I crafted 3 stick" line.
fn crafted_item(line: &str) -> Option<String> {
    let rest = line.strip_prefix("I crafted ")?;
    let (count, item) = rest.split_once(' ')?;
    count.parse::<u32>().ok()?;
    Some(item.trim().to_string())
}
