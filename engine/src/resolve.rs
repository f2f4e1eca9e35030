//! Runs a skill after its unmet prerequisites: the graph plans from the live inventory, each
//! provider runs once (with the count it must make when it takes one), and what it was to
//! provide is checked in the inventory before the next step starts.

use std::time::{Duration, Instant};

use graph::{DEFAULT_MAX_DEPTH, Inventory, Plan, PlanError, Step};
use serde::Serialize;

use crate::{BotBackend, Engine, EngineError, RunOutcome, SkillError, SkillErrorKind};

/// A skill run through the resolver: the plan, each prerequisite's run, and the skill's own.
#[derive(Clone, Debug, Serialize)]
pub struct ResolvedRun {
    pub plan: Option<Plan>,
    pub prerequisites: Vec<RunOutcome>,
    /// The skill's own run; a failed prerequisite fails it with the chain that led there.
    #[serde(flatten)]
    pub outcome: RunOutcome,
}

impl Engine {
    /// Plans `skill`'s prerequisites against the bot's inventory, runs the unmet ones, then
    /// the skill, all within `limit`.
    pub async fn run_resolved(
        &self,
        skill: &str,
        args: Vec<serde_json::Value>,
        limit: Duration,
    ) -> Result<ResolvedRun, EngineError> {
        let started = Instant::now();
        let deadline = started + limit;
        let library = self.library();
        let plan =
            match library
                .graph
                .plan(skill, &live_inventory(&*self.backend), DEFAULT_MAX_DEPTH)
            {
                Ok(plan) => plan,
                // The engine's own error for an unknown skill lists the closest names.
                Err(PlanError::UnknownSkill { .. }) => {
                    let outcome = self.run(skill, args, limit).await?;
                    return Ok(ResolvedRun {
                        plan: None,
                        prerequisites: Vec::new(),
                        outcome,
                    });
                }
                Err(err) => {
                    let outcome = failure(skill, err.to_string(), Vec::new(), started);
                    return Ok(ResolvedRun {
                        plan: None,
                        prerequisites: Vec::new(),
                        outcome,
                    });
                }
            };
        self.emit(crate::EngineEvent::Plan(plan.clone()));
        let mut prerequisites = Vec::new();
        for step in plan.prerequisites() {
            if let Some(reason) = self.run_step(step, deadline, &mut prerequisites).await? {
                let message = format!("{}: {reason}", step.chain.join(" -> "));
                let outcome = failure(skill, message, said(&prerequisites), started);
                return Ok(ResolvedRun {
                    plan: Some(plan),
                    prerequisites,
                    outcome,
                });
            }
        }
        let mut outcome = self
            .run(
                skill,
                args,
                deadline.saturating_duration_since(Instant::now()),
            )
            .await?;
        let mut chat = said(&prerequisites);
        chat.append(&mut outcome.chat);
        outcome.chat = chat;
        outcome.elapsed = started.elapsed();
        Ok(ResolvedRun {
            plan: Some(plan),
            prerequisites,
            outcome,
        })
    }

    /// Runs one step; `Some(reason)` when it failed or did not provide what it was for.
    async fn run_step(
        &self,
        step: &Step,
        deadline: Instant,
        runs: &mut Vec<RunOutcome>,
    ) -> Result<Option<String>, EngineError> {
        let calls: Vec<Vec<serde_json::Value>> = if step.batch {
            vec![vec![step.runs.into()]]
        } else {
            vec![Vec::new(); step.runs as usize]
        };
        for args in calls {
            let outcome = self
                .run(
                    &step.skill,
                    args,
                    deadline.saturating_duration_since(Instant::now()),
                )
                .await?;
            let error = outcome.error.as_ref().map(ToString::to_string);
            runs.push(outcome);
            if let Some(error) = error {
                return Ok(Some(error));
            }
        }
        let inventory = live_inventory(&*self.backend);
        for provision in &step.provides {
            let has = inventory.count(&provision.item);
            if has < provision.needed {
                let said = runs
                    .last()
                    .and_then(|run| run.chat.last())
                    .map(|line| format!("{line} "))
                    .unwrap_or_default();
                return Ok(Some(format!(
                    "{said}(has {has} of the {} {} needed)",
                    provision.needed, provision.item
                )));
            }
        }
        Ok(None)
    }
}

/// Everything the runs said, in order.
fn said(runs: &[RunOutcome]) -> Vec<String> {
    runs.iter()
        .flat_map(|run| run.chat.iter().cloned())
        .collect()
}

fn live_inventory(backend: &dyn BotBackend) -> Inventory {
    backend
        .inventory()
        .unwrap_or_default()
        .into_iter()
        .map(|slot| (slot.name, slot.count))
        .collect()
}

fn failure(skill: &str, message: String, chat: Vec<String>, started: Instant) -> RunOutcome {
    RunOutcome {
        skill: skill.to_string(),
        success: false,
        result: serde_json::Value::Null,
        error: Some(SkillError::new(SkillErrorKind::Prerequisite, message)),
        chat,
        log: Vec::new(),
        elapsed: started.elapsed(),
    }
}
