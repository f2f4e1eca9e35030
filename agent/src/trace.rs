//! The run's trace: one JSON object per line, written as it happens (an iteration with its
//! observation, prompts, answers, chosen skill, result, inventory change and timings; a lost
//! and a regained connection; the summary), so a run cut short still leaves what it did.

use std::io::Write;
use std::path::Path;
use std::time::Instant;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::llm::{LlmClient, LlmError, Message};

/// One question to the language model and what came of it.
#[derive(Clone, Debug, Serialize)]
pub struct Exchange {
    /// planner, actor or critic.
    pub role: &'static str,
    pub prompt: Vec<Message>,
    /// The model's words, two when it was asked again for JSON.
    pub answers: Vec<String>,
    pub error: Option<String>,
    pub seconds: f64,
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
    exchanges.push(Exchange {
        role,
        prompt,
        answers,
        error,
        seconds: started.elapsed().as_secs_f64(),
    });
    outcome.map(|answer| answer.value)
}

/// Where trace lines go; nowhere when no file was asked for.
pub struct Trace {
    file: Option<std::io::BufWriter<std::fs::File>>,
}

impl Trace {
    pub fn create(path: Option<&Path>) -> std::io::Result<Trace> {
        let file = path
            .map(std::fs::File::create)
            .transpose()?
            .map(std::io::BufWriter::new);
        Ok(Trace { file })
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
