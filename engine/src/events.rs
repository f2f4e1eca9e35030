//! What the engine tells its subscribers (a live viewer, a log): each skill run as it starts
//! and ends, and each prerequisite plan before its steps run.

use serde::Serialize;

use crate::{RunOutcome, SkillError};

#[derive(Clone, Debug, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum EngineEvent {
    /// The resolver planned a skill's prerequisites; the planned skill is the last step.
    Plan(graph::Plan),
    SkillStarted {
        skill: String,
        args: Vec<serde_json::Value>,
    },
    SkillFinished {
        skill: String,
        seconds: f64,
        result: serde_json::Value,
        chat: Vec<String>,
    },
    SkillFailed {
        skill: String,
        seconds: f64,
        error: SkillError,
    },
}

impl EngineEvent {
    /// `SkillFinished` or `SkillFailed`, as the run went.
    pub fn ended(outcome: &RunOutcome) -> EngineEvent {
        let (skill, seconds) = (outcome.skill.clone(), outcome.elapsed.as_secs_f64());
        match &outcome.error {
            Some(error) => EngineEvent::SkillFailed {
                skill,
                seconds,
                error: error.clone(),
            },
            None => EngineEvent::SkillFinished {
                skill,
                seconds,
                result: outcome.result.clone(),
                chat: outcome.chat.clone(),
            },
        }
    }
}
