//! What the planner, the actor and the critic tell the language model. Each asks for one
//! JSON object and names its fields, so that any chat model can answer.

use crate::llm::Message;
use crate::observation::{InventoryDiff, Observation};
use crate::retrieval::Ranked;

/// How the planner is asked: a whole plan at once, the next task each time, or the next
/// novel thing to learn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Mode {
    /// The whole list of subgoals for the goal, planned again after a failure.
    LongTerm,
    /// The next task from the current state, until the model says the goal is met.
    Dynamic,
    /// The next task worth learning, with no goal.
    Explore,
}

const BOT: &str = "You direct a bot in Minecraft (Java Edition, survival). The bot acts only by running named \
skills: small programs that mine, craft, smelt, fight, farm and so on, each gathering what it needs first. \
You never write code.";

const SUBGOALS: &str = "A subgoal or task is one short phrase with one verb and one thing, and a number when more \
than one is needed: \"mine 3 iron ore\", \"craft a stone sword\", \"cook 2 beef\". Leave out what the bot \
already has.";

/// What the planner knows of the run so far.
pub struct History<'a> {
    pub completed: &'a [String],
    pub failed: &'a [String],
    /// The critic's last word on a failure.
    pub critique: Option<&'a str>,
}

fn history(history: &History) -> String {
    let list = |tasks: &[String]| {
        if tasks.is_empty() {
            "none".to_string()
        } else {
            tasks.join("; ")
        }
    };
    let mut text = format!(
        "Done so far: {}\nFailed so far: {}\n",
        list(history.completed),
        list(history.failed)
    );
    if let Some(critique) = history.critique {
        text.push_str(&format!("What went wrong last time: {critique}\n"));
    }
    text
}

pub fn planner(
    mode: Mode,
    goal: Option<&str>,
    observation: &Observation,
    past: &History,
) -> Vec<Message> {
    let (job, answer) = match mode {
        Mode::LongTerm => (
            "Write every subgoal, in the order the bot should do them, that takes it from where it stands to the \
             goal. Earlier subgoals must provide what later ones use (tools before the ores they mine, fuel \
             before smelting).",
            r#"{"reasoning": "why this order", "plan": ["first subgoal", "second subgoal"]}"#,
        ),
        Mode::Dynamic => (
            "Choose the single next task that brings the bot closest to the goal from its present state. When \
             the observation shows the goal is already met, say so instead of giving a task.",
            r#"{"reasoning": "what the state shows", "task": "the next task", "goal_met": false}"#,
        ),
        Mode::Explore => (
            "There is no fixed goal: the bot should learn as much of the game as it can. Choose one next task \
             that is new (not in the lists of done or failed tasks unless the situation has changed), within \
             reach with what the bot has and sees, and that opens the way to better tools, armour, food or \
             materials.",
            r#"{"reasoning": "why this task now", "task": "the next task"}"#,
        ),
    };
    let system = format!(
        "{BOT}\n\n{job}\n\n{SUBGOALS}\n\nAnswer with this JSON object and nothing else:\n{answer}"
    );
    let goal = goal
        .map(|goal| format!("Goal: {goal}\n"))
        .unwrap_or_default();
    vec![
        Message::system(system),
        Message::user(format!(
            "{goal}{}\n{}",
            observation.describe(),
            history(past)
        )),
    ]
}

pub fn actor(
    task: &str,
    candidates: &[(Ranked, String)],
    last_skill: Option<&str>,
    critique: Option<&str>,
) -> Vec<Message> {
    let system = format!(
        "{BOT}\n\nYou choose which skill carries out a task. You are shown the task and the skills that seem \
         closest to it, each with what it does. Choose the one whose description fits the task best, by its \
         name exactly as written. When the task asks for several of something and the skill takes a count, \
         give it as the argument.\n\nAnswer with this JSON object and nothing else:\n\
         {{\"reasoning\": \"why this skill\", \"skill\": \"skillName\", \"args\": []}}"
    );
    let mut user = format!("Task: {task}\n\nSkills:\n");
    for (ranked, description) in candidates {
        user.push_str(&format!("- {}: {description}\n", ranked.skill));
    }
    if let Some(skill) = last_skill {
        user.push_str(&format!("\nSkill run for the previous task: {skill}\n"));
    }
    if let Some(critique) = critique {
        user.push_str(&format!("What went wrong last time: {critique}\n"));
    }
    vec![Message::system(system), Message::user(user)]
}

/// The actor's answer named no skill of the shortlist: it is told so and asked again.
pub fn actor_correction(
    answer: &str,
    skill: &str,
    candidates: &[(Ranked, String)],
) -> Vec<Message> {
    let names: Vec<&str> = candidates
        .iter()
        .map(|(ranked, _)| ranked.skill.as_str())
        .collect();
    vec![
        Message::assistant(answer),
        Message::user(format!(
            "There is no skill named {skill:?}. Choose one of: {}. Answer with the JSON only.",
            names.join(", ")
        )),
    ]
}

pub struct CriticInput<'a> {
    pub task: &'a str,
    pub skill: &'a str,
    /// The skill's own report: returned value or error, and what it said.
    pub report: &'a str,
    pub before: &'a Observation,
    pub after: &'a Observation,
    pub diff: &'a InventoryDiff,
}

pub fn critic(input: &CriticInput) -> Vec<Message> {
    let system = format!(
        "{BOT}\n\nYou judge whether a task was done. Judge by the evidence of the inventory and the \
         surroundings, not by what the skill claims. When the task was not done, say in one or two sentences \
         what went wrong and what the bot should do differently (get a missing tool, go elsewhere, eat first).\n\n\
         Answer with this JSON object and nothing else:\n\
         {{\"reasoning\": \"what the evidence shows\", \"success\": true, \"critique\": \"\"}}"
    );
    let user = format!(
        "Task: {}\nSkill run: {}\nSkill report: {}\nInventory change: {}\n\nBefore:\n{}\nAfter:\n{}",
        input.task,
        input.skill,
        input.report,
        input.diff.describe(),
        input.before.describe(),
        input.after.describe()
    );
    vec![Message::system(system), Message::user(user)]
}
