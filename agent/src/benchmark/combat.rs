//! `odyssey bench combat`: the paper's long-term planning tasks. The agent prepares for a
//! fight (a language model plans the equipment for the named monsters; the embedded planner
//! makes a stone sword), then an arena is built around the bot (`combatEnv`), the monsters are
//! summoned into it (`summonMob`) and fought one by one (`killMob`). Multi-round runs start
//! again on a fresh world after a lost round, the planner told how the last one went.
//! Metrics: success, remaining health, time, language-model calls.

use std::future::Future;

use serde::{Deserialize, Serialize};
use serde_json::json;

use super::{Provenance, Setup};
use crate::play::prompts::Mode;

#[derive(Clone, Copy, Debug)]
pub struct Task {
    pub name: &'static str,
    /// Each monster type and how many.
    pub monsters: &'static [(&'static str, u32)],
}

pub const TASKS: [Task; 8] = [
    Task {
        name: "1 zombie",
        monsters: &[("zombie", 1)],
    },
    Task {
        name: "1 skeleton",
        monsters: &[("skeleton", 1)],
    },
    Task {
        name: "1 spider",
        monsters: &[("spider", 1)],
    },
    Task {
        name: "1 zombified_piglin",
        monsters: &[("zombified_piglin", 1)],
    },
    Task {
        name: "1 zombie, 1 skeleton",
        monsters: &[("zombie", 1), ("skeleton", 1)],
    },
    Task {
        name: "1 zombie, 1 spider",
        monsters: &[("zombie", 1), ("spider", 1)],
    },
    Task {
        name: "1 zombie, 1 skeleton, 1 spider",
        monsters: &[("zombie", 1), ("skeleton", 1), ("spider", 1)],
    },
    Task {
        name: "3 zombie",
        monsters: &[("zombie", 3)],
    },
];

const NOT_EMULATED: [&str; 2] = [
    "mobs walk straight at the bot with no pathfinding and deal no knockback; skeletons' arrows are not simulated: half the shots hit at once",
    "spiders are hostile in light, zombified piglins only once hit; no creepers",
];

/// The arena of the paper: 10 high, radius 15, floor at y 100; mobs 5 to 10 blocks away.
const ARENA: (u32, u32, i32) = (10, 15, 100);
const SUMMON_RADIUS: u32 = 5;
/// Seconds one kill may take.
const KILL_SECONDS: u32 = 120;

pub fn task_named(name: &str) -> Option<Task> {
    TASKS
        .iter()
        .copied()
        .find(|task| task.name.replace(", ", "+").replace(' ', "-") == name)
}

#[derive(Clone, Debug)]
pub struct Options {
    /// Its limit is the game time the preparation may take.
    pub suite: super::Options<Task>,
    /// 1: single-round; more: the plan is made again after a lost round.
    pub rounds: usize,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Round {
    pub round: usize,
    pub success: bool,
    pub health: f32,
    pub seconds: f64,
    pub llm_calls: usize,
    /// Each monster fought and whether it died.
    pub kills: Vec<(String, bool)>,
    /// Weapons and armour carried into the fight.
    pub equipment: Vec<String>,
    /// What went wrong, told to the next round's planner.
    pub critique: Option<String>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TaskRun {
    pub task: String,
    pub seed: i64,
    pub success: bool,
    pub rounds: Vec<Round>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TaskSummary {
    pub task: String,
    pub runs: usize,
    pub successes: usize,
    pub mean_health: Option<f64>,
    pub mean_minutes: Option<f64>,
    pub std_minutes: Option<f64>,
    pub mean_llm_calls: f64,
    pub mean_rounds: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Results {
    #[serde(flatten)]
    pub provenance: Provenance,
    pub rounds: usize,
    pub runs: Vec<TaskRun>,
    pub summary: Vec<TaskSummary>,
}

/// What the planner is asked to prepare.
fn goal(setup: &Setup, task: &Task, last: Option<&Round>) -> String {
    let base = match setup.llm {
        Some(_) => format!(
            "get the weapons and armour to defeat {} in a closed arena",
            task.name
        ),
        // The embedded planner plans items: one weapon that kills each of these in a few hits.
        None => "craft a stone sword".to_string(),
    };
    match last.and_then(|round| {
        round
            .critique
            .as_deref()
            .map(|critique| (critique, &round.equipment))
    }) {
        Some((critique, equipment)) if equipment.is_empty() => {
            format!("{base} (the last round, with no equipment: {critique})")
        }
        Some((critique, equipment)) => format!(
            "{base} (the last round, with {}: {critique})",
            equipment.join(", ")
        ),
        None => base,
    }
}

/// The arena, the monsters, the fight.
fn finale(task: &Task) -> Vec<(String, Vec<serde_json::Value>)> {
    let (height, radius, y) = ARENA;
    let mut steps = vec![
        (
            "combatEnv".to_string(),
            vec![json!(height), json!(radius), json!(y)],
        ),
        ("equipArmor".to_string(), vec![]),
    ];
    for (monster, count) in task.monsters {
        steps.push((
            "summonMob".into(),
            vec![json!(count), json!(SUMMON_RADIUS), json!(monster)],
        ));
    }
    for (monster, count) in task.monsters {
        for _ in 0..*count {
            steps.push(("killMob".into(), vec![json!(monster), json!(KILL_SECONDS)]));
        }
    }
    steps
}

fn is_equipment(item: &str) -> bool {
    [
        "_sword",
        "_axe",
        "_helmet",
        "_chestplate",
        "_leggings",
        "_boots",
        "shield",
        "bow",
        "arrow",
    ]
    .iter()
    .any(|kind| item.ends_with(kind))
}

async fn round(
    options: &Options,
    task: &Task,
    seed: i64,
    number: usize,
    last: Option<&Round>,
) -> anyhow::Result<Round> {
    let goal = goal(&options.suite.setup, task, last);
    let run_options =
        options
            .suite
            .setup
            .run_options(Some(&goal), Mode::LongTerm, seed, 12, options.suite.limit);
    let (summary, hooks) = options.suite.setup.play(run_options, finale(task)).await?;
    let killed = |outcome: &engine::RunOutcome| outcome.success && outcome.result == json!(true);
    let kills: Vec<(String, bool)> = hooks
        .finale_runs
        .iter()
        .filter(|outcome| outcome.skill == "killMob")
        .zip(
            task.monsters
                .iter()
                .flat_map(|(monster, count)| std::iter::repeat_n(*monster, *count as usize)),
        )
        .map(|(outcome, monster)| (monster.to_string(), killed(outcome)))
        .collect();
    let expected: u32 = task.monsters.iter().map(|(_, count)| count).sum();
    // A bot that died respawns with full health: its deaths, not its health, say it lost.
    let won = kills.len() == expected as usize
        && kills.iter().all(|(_, killed)| *killed)
        && summary.deaths == 0;
    let set_up_error = hooks
        .finale_runs
        .iter()
        .find(|outcome| !outcome.success)
        .and_then(|outcome| outcome.error.as_ref());
    let critique = (!won).then(|| match set_up_error {
        Some(error) => format!("the fight could not be held: {}", error.message),
        None => {
            let alive: Vec<&str> = kills
                .iter()
                .filter(|(_, killed)| !killed)
                .map(|(monster, _)| monster.as_str())
                .collect();
            let alive = if alive.is_empty() {
                "none".into()
            } else {
                alive.join(", ")
            };
            let died = if summary.deaths > 0 {
                "the bot died in the fight; "
            } else {
                ""
            };
            // What the first kill that failed said or threw: why a monster is left.
            let why = hooks
                .finale_runs
                .iter()
                .filter(|outcome| outcome.skill == "killMob")
                .find(|outcome| !killed(outcome))
                .and_then(|outcome| {
                    outcome
                        .error
                        .as_ref()
                        .map(|error| error.message.clone())
                        .or_else(|| outcome.chat.last().cloned())
                })
                .map(|said| format!(" (killMob: {said})"))
                .unwrap_or_default();
            format!(
                "{died}health {:.0}/20 at the end; still alive: {alive}{why}",
                summary.final_health
            )
        }
    });
    Ok(Round {
        round: number,
        success: won,
        health: summary.final_health,
        seconds: summary.play_seconds(),
        llm_calls: summary.llm_calls,
        kills,
        equipment: summary
            .final_inventory
            .keys()
            .filter(|item| is_equipment(item))
            .cloned()
            .collect(),
        critique,
    })
}

/// The suite's name in its results (`--resume` checks it).
pub const BENCHMARK: &str = "long-term planning: combat tasks (Odyssey)";

impl super::SuiteRun for TaskRun {
    fn task(&self) -> &str {
        &self.task
    }
    fn seed(&self) -> i64 {
        self.seed
    }
}

impl super::Suite for Options {
    type Task = Task;
    type Run = TaskRun;
    type Results = Results;
    fn tasks(&self) -> Vec<Task> {
        self.suite.tasks.clone()
    }
    fn seeds(&self) -> Vec<i64> {
        self.suite.seeds()
    }
    fn task_name(task: Task) -> &'static str {
        task.name
    }
    fn play(&self, task: Task, seed: i64) -> impl Future<Output = anyhow::Result<TaskRun>> {
        rounds(self, task, seed)
    }
    fn results(&self, runs: Vec<TaskRun>) -> Results {
        let summary = self
            .suite
            .tasks
            .iter()
            .map(|task| summarize(task.name, &runs))
            .collect();
        Results {
            provenance: self
                .suite
                .setup
                .provenance(BENCHMARK, self.suite.seeds(), &NOT_EMULATED),
            rounds: self.rounds.max(1),
            runs,
            summary,
        }
    }
}

/// Rounds until one is won or the rounds allowed are spent.
async fn rounds(options: &Options, task: Task, seed: i64) -> anyhow::Result<TaskRun> {
    let mut rounds: Vec<Round> = Vec::new();
    while rounds.len() < options.rounds.max(1) && !rounds.last().is_some_and(|round| round.success)
    {
        let next = round(options, &task, seed, rounds.len() + 1, rounds.last()).await?;
        rounds.push(next);
    }
    Ok(TaskRun {
        task: task.name.into(),
        seed,
        success: rounds.last().is_some_and(|round| round.success),
        rounds,
    })
}

pub fn summarize(task: &str, runs: &[TaskRun]) -> TaskSummary {
    let mine: Vec<&TaskRun> = runs.iter().filter(|run| run.task == task).collect();
    let won: Vec<&TaskRun> = mine.iter().copied().filter(|run| run.success).collect();
    let minutes: Vec<f64> = won
        .iter()
        .map(|run| run.rounds.iter().map(|round| round.seconds).sum::<f64>() / 60.0)
        .collect();
    let (mean_minutes, std_minutes) = super::mean_std(&minutes);
    let health: Vec<f64> = won
        .iter()
        .filter_map(|run| run.rounds.last())
        .map(|round| f64::from(round.health))
        .collect();
    let per_run = |value: fn(&TaskRun) -> f64| {
        super::mean(&mine.iter().map(|run| value(run)).collect::<Vec<_>>()).unwrap_or(0.0)
    };
    TaskSummary {
        task: task.into(),
        runs: mine.len(),
        successes: won.len(),
        mean_health: super::mean(&health),
        mean_minutes,
        std_minutes,
        mean_llm_calls: per_run(|run| {
            run.rounds
                .iter()
                .map(|round| round.llm_calls)
                .sum::<usize>() as f64
        }),
        mean_rounds: per_run(|run| run.rounds.len() as f64),
    }
}

/// Task, success rate, remaining health, time, LLM calls, rounds.
pub fn markdown(results: &Results) -> String {
    let rows = results.summary.iter().map(|row| {
        vec![
            row.task.clone(),
            format!("{:.1}%", super::success_rate(row.successes, row.runs)),
            row.mean_health
                .map_or("-".into(), |health| format!("{health:.1}")),
            super::format_mean_std(row.mean_minutes, row.std_minutes),
            format!("{:.1}", row.mean_llm_calls),
            format!("{:.1}", row.mean_rounds),
        ]
    });
    super::table(
        &[
            "Task",
            "Success",
            "Health left",
            "Time (min)",
            "LLM calls",
            "Rounds",
        ],
        rows,
        &[
            format!("at most {} round(s) per run\n", results.rounds),
            super::footnote(&results.provenance),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fight_summons_every_monster_before_killing_each() {
        let steps: Vec<String> = finale(&TASKS[7])
            .into_iter()
            .map(|(skill, args)| format!("{skill}{args:?}"))
            .collect();
        assert_eq!(steps[0], "combatEnv[Number(10), Number(15), Number(100)]");
        assert_eq!(
            &steps[1..],
            [
                "equipArmor[]",
                "summonMob[Number(3), Number(5), String(\"zombie\")]",
                "killMob[String(\"zombie\"), Number(120)]",
                "killMob[String(\"zombie\"), Number(120)]",
                "killMob[String(\"zombie\"), Number(120)]",
            ]
        );
        assert_eq!(
            task_named("1-zombie+1-spider").map(|task| task.name),
            Some("1 zombie, 1 spider")
        );
    }

    #[test]
    fn a_lost_round_tells_the_next_plan_its_equipment_and_critique() {
        let setup = Setup {
            server: None,
            world: "generated".into(),
            llm: None,
            skills_dirs: vec![],
            embedding_model: None,
            lanes: crate::benchmark::Lanes::new(1),
            commit: "abc1234".into(),
        };
        let lost = Round {
            round: 1,
            success: false,
            health: 20.0,
            seconds: 60.0,
            llm_calls: 0,
            kills: vec![("zombie".into(), false)],
            equipment: vec!["stone_sword".into()],
            critique: Some(
                "the bot died in the fight; health 20/20 at the end; still alive: zombie".into(),
            ),
        };
        assert_eq!(goal(&setup, &TASKS[7], None), "craft a stone sword");
        assert_eq!(
            goal(&setup, &TASKS[7], Some(&lost)),
            "craft a stone sword (the last round, with stone_sword: the bot died in the fight; health 20/20 at the end; still alive: zombie)"
        );
        let won = Round {
            success: true,
            critique: None,
            ..lost
        };
        assert_eq!(goal(&setup, &TASKS[7], Some(&won)), "craft a stone sword");
    }
}
