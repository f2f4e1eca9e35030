//! The critic: was the task done? The evidence comes first: a skill that failed did not do
//! it, and a skill that declares what it yields did it only if the inventory now holds
//! that. The language model judges what the evidence cannot (skills that yield no item)
//! and, on a failure, says what went wrong for the planner and the actor to read.

use graph::SkillGraph;
use serde::{Deserialize, Serialize};

use crate::llm::LlmClient;
use crate::prompts::CriticInput;
use crate::trace::{Exchange, ask};

#[derive(Clone, Debug, Serialize)]
pub struct Verdict {
    pub success: bool,
    /// What the inventory and the skill's outcome say, when they settle it.
    pub evidence: Option<bool>,
    /// The model's judgement, when it was asked and answered.
    pub model: Option<bool>,
    /// What went wrong, for the next prompts; empty on success.
    pub critique: String,
}

#[derive(Deserialize)]
struct Answer {
    success: bool,
    #[serde(default)]
    critique: String,
}

/// What the evidence says: `Some(false)` when the skill failed or lacks what it yields,
/// `Some(true)` when it holds what it yields, `None` when the skill yields no item.
pub fn evidence(
    graph: &SkillGraph,
    skill: &str,
    succeeded: bool,
    after: &crate::observation::Observation,
) -> Option<bool> {
    if !succeeded {
        return Some(false);
    }
    let yields = &graph.skill(skill)?.meta.yields;
    if yields.is_empty() {
        return None;
    }
    Some(
        yields
            .iter()
            .any(|made| after.inventory.keys().any(|name| made.matches(name))),
    )
}

pub async fn judge(
    llm: Option<&LlmClient>,
    graph: &SkillGraph,
    input: &CriticInput<'_>,
    succeeded: bool,
    error: Option<&str>,
    exchanges: &mut Vec<Exchange>,
) -> Verdict {
    let evidence = evidence(graph, input.skill, succeeded, input.after);
    let answer = match llm {
        Some(llm) => {
            match ask::<Answer>(llm, "critic", crate::prompts::critic(input), exchanges).await {
                Ok(answer) => Some(answer),
                Err(err) => {
                    tracing::warn!("the critic's answer: {err}; judging by the evidence alone");
                    None
                }
            }
        }
        None => None,
    };
    let model = answer.as_ref().map(|answer| answer.success);
    let success = evidence.or(model).unwrap_or(succeeded);
    let critique = match (success, &answer, error) {
        (true, _, _) => String::new(),
        (false, Some(answer), _) if !answer.critique.trim().is_empty() => {
            answer.critique.trim().to_string()
        }
        (false, _, Some(error)) => error.to_string(),
        (false, _, None) => format!(
            "{} ended without what it yields ({})",
            input.skill,
            input.diff.describe()
        ),
    };
    Verdict {
        success,
        evidence,
        model,
        critique,
    }
}
