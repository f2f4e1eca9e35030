//! The run's trace: one JSON object per line, written as it happens (an iteration with its
//! observation, prompts, answers, chosen skill, result, inventory change and timings; a lost
//! and a regained connection; the summary), so a run cut short still leaves what it did.

use std::io::Write;
use std::path::Path;
use std::time::Instant;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::llm::{LlmClient, LlmError, Message};
use crate::play::Summary;
use crate::play::actor::Choice;
use crate::play::critic::Verdict;
use crate::play::observation::{InventoryDiff, Observation};
use crate::play::planner::Task;
use crate::play::prompts::Mode;

/// The trace's lines, by their `event`.
#[derive(Serialize)]
#[serde(tag = "event", rename_all = "snake_case")]
pub(super) enum Line<'a> {
    Start {
        goal: Option<&'a str>,
        mode: Mode,
        model: &'a str,
        retriever: &'a str,
        retriever_note: Option<&'a str>,
        server: &'a str,
    },
    Iteration(Box<IterationRecord>),
    Disconnected {
        iteration: usize,
        reason: String,
    },
    Reconnected {
        iteration: usize,
        tries: u32,
        seconds: f64,
    },
    End(&'a Summary),
    /// The end of a run that ended without a summary.
    #[serde(rename = "end")]
    Aborted {
        ended: String,
    },
}

#[derive(Serialize)]
pub(super) struct IterationRecord {
    pub iteration: usize,
    pub observation: Observation,
    pub exchanges: Vec<Exchange>,
    pub task: Option<Task>,
    /// Why nothing ran, when nothing did.
    pub skipped: Option<String>,
    pub choice: Option<Choice>,
    pub run: Option<engine::ResolvedRun>,
    pub inventory_diff: Option<InventoryDiff>,
    pub verdict: Option<Verdict>,
    pub timings: Timings,
    pub ticks: u64,
}

impl IterationRecord {
    /// The line of iteration `iteration`, begun from `observation`; its steps fill it in.
    pub fn new(iteration: usize, observation: Observation) -> IterationRecord {
        IterationRecord {
            iteration,
            observation,
            exchanges: Vec::new(),
            task: None,
            skipped: None,
            choice: None,
            run: None,
            inventory_diff: None,
            verdict: None,
            timings: Timings::default(),
            ticks: 0,
        }
    }
}

#[derive(Default, Serialize)]
pub(super) struct Timings {
    pub plan: f64,
    pub act: f64,
    pub run: f64,
    pub critique: f64,
}

/// One question to the language model and what came of it.
#[derive(Clone, Debug, Serialize)]
pub struct Exchange {
    /// planner, actor or critic.
    pub role: &'static str,
    /// Empty when the model went on from the exchange before (the same prompt).
    pub prompt: Vec<Message>,
    /// The model's words, two when it was asked again for JSON.
    pub answers: Vec<String>,
    pub error: Option<String>,
    pub seconds: f64,
    /// When a local model chose among known answers: each with its log-likelihood.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub scores: Vec<OptionScore>,
}

impl Exchange {
    /// An exchange that began at `started` and ends now, without scores.
    fn since(
        started: Instant,
        role: &'static str,
        prompt: Vec<Message>,
        answers: Vec<String>,
        error: Option<String>,
    ) -> Exchange {
        Exchange {
            role,
            prompt,
            answers,
            error,
            seconds: started.elapsed().as_secs_f64(),
            scores: Vec::new(),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct OptionScore {
    pub option: String,
    pub log_likelihood: f32,
}

/// Asks `client` for JSON of type `T` and records the exchange.
pub async fn ask<T: DeserializeOwned>(
    client: &LlmClient,
    role: &'static str,
    prompt: Vec<Message>,
    exchanges: &mut Vec<Exchange>,
) -> Result<T, LlmError> {
    let started = Instant::now();
    let outcome = client.chat_json::<T>(&prompt).await;
    let (answers, error) = match &outcome {
        Ok(answer) => (answer.answers.clone(), None),
        Err(LlmError::NotJson { answer, .. }) => (
            vec![answer.clone()],
            outcome.as_ref().err().map(ToString::to_string),
        ),
        Err(err) => (Vec::new(), Some(err.to_string())),
    };
    exchanges.push(Exchange::since(started, role, prompt, answers, error));
    outcome.map(|answer| answer.value)
}

/// Asks a model that scores options ([`LlmClient::scores_options`]) which of `options`
/// follows `answer_start` (then `answer_end`), and records the exchange: the answer as if the
/// model had written it, and every option's score.
pub async fn choose(
    client: &LlmClient,
    role: &'static str,
    prompt: Vec<Message>,
    answer: (&str, &str),
    options: &[String],
    exchanges: &mut Vec<Exchange>,
) -> Result<usize, LlmError> {
    let (answer_start, answer_end) = answer;
    let started = Instant::now();
    let outcome = client
        .choose(&prompt, answer_start, options, answer_end)
        .await;
    let (answers, error, scores) = match &outcome {
        Ok(scored) => (
            vec![format!(
                "{answer_start}{}{answer_end}",
                options[scored.best]
            )],
            None,
            options
                .iter()
                .zip(&scored.scores)
                .map(|(option, score)| OptionScore {
                    option: option.clone(),
                    log_likelihood: *score,
                })
                .collect(),
        ),
        Err(err) => (Vec::new(), Some(err.to_string()), Vec::new()),
    };
    exchanges.push(Exchange {
        scores,
        ..Exchange::since(started, role, prompt, answers, error)
    });
    outcome.map(|scored| scored.best)
}

/// Asks for the rest of an answer begun with `answer_start` and records it as an exchange of
/// its own, its prompt left empty (the exchange before it, which chose the beginning, has it).
pub async fn go_on(
    client: &LlmClient,
    role: &'static str,
    prompt: &[Message],
    answer_start: &str,
    max_tokens: usize,
    exchanges: &mut Vec<Exchange>,
) -> Result<String, LlmError> {
    let started = Instant::now();
    let outcome = client.go_on(prompt, answer_start, max_tokens).await;
    let (answers, error) = match &outcome {
        Ok(text) => (vec![format!("{answer_start}{text}")], None),
        Err(err) => (Vec::new(), Some(err.to_string())),
    };
    exchanges.push(Exchange::since(started, role, Vec::new(), answers, error));
    outcome
}

/// Where trace lines go; nowhere when no file was asked for.
pub struct Trace {
    file: Option<std::io::BufWriter<std::fs::File>>,
    ended: bool,
}

impl Trace {
    /// Opens `path` to add to: an existing trace keeps its runs (each starts with a `start`
    /// line and ends with an `end` line), unless `overwrite` says to begin it afresh.
    pub fn open(path: Option<&Path>, overwrite: bool) -> std::io::Result<Trace> {
        let file = path
            .map(|path| {
                let mut options = std::fs::OpenOptions::new();
                options.create(true);
                if overwrite {
                    options.write(true).truncate(true);
                } else {
                    options.append(true);
                }
                options.open(path)
            })
            .transpose()?
            .map(std::io::BufWriter::new);
        Ok(Trace { file, ended: false })
    }

    /// Writes the run's last line.
    pub fn end(&mut self, line: &impl Serialize) {
        self.write(line);
        self.ended = true;
    }

    /// Writes one line and flushes it; a trace that cannot be written is reported once
    /// and then left off, the run goes on.
    pub fn write(&mut self, line: &impl Serialize) {
        let Some(file) = &mut self.file else { return };
        let written = serde_json::to_writer(&mut *file, line)
            .map_err(std::io::Error::other)
            .and_then(|()| file.write_all(b"\n"))
            .and_then(|()| file.flush());
        if let Err(err) = written {
            tracing::error!("cannot write the trace any more: {err}");
            self.file = None;
        }
    }
}

/// A run that ends without [`Trace::end`] (a panic) still says so in its trace.
impl Drop for Trace {
    fn drop(&mut self) {
        if !self.ended {
            self.write(&serde_json::json!({
                "event": "end",
                "ended": "the run stopped unexpectedly (see the log)",
            }));
        }
    }
}
