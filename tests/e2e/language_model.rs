//! A real language model in the loop: Gemma 3 270M (the GGUF `scripts/setup` assembles into
//! `models/`) served by llama.cpp (`tests/llm/llama-server.mjs`, node-llama-cpp 3.21.1) over
//! OpenAI's chat-completions API, answering the agent's planner as Ollama or vLLM would.
//! The small base model is not expected to finish; the run must end with its stated reason.

use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command};

use serde_json::Value;

use crate::support::{json_lines as lines, node_server};

/// The model the tests play with.
pub fn gemma() -> PathBuf {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/gemma-3-270m-q4_k_m.gguf");
    assert!(
        path.is_file(),
        "{} is missing: ./scripts/setup assembles it",
        path.display()
    );
    path
}

/// llama.cpp serving `model`, stopped on drop.
pub struct LlamaServer {
    child: Child,
    _stdin: ChildStdin,
    pub url: String,
    dir: tempfile::TempDir,
}

impl LlamaServer {
    pub fn start(model: &Path) -> LlamaServer {
        let dir = tempfile::tempdir().unwrap();
        // One core: the e2e tests run three at a time on two cores, and llama.cpp's threads,
        // busy-waiting on each other, would starve them.
        let (child, stdin, port) = node_server(
            "llama-server.mjs",
            &[
                model.as_os_str(),
                dir.path().join("requests.jsonl").as_os_str(),
            ],
            &[("LLAMA_THREADS", "1")],
        );
        LlamaServer {
            child,
            _stdin: stdin,
            url: format!("http://127.0.0.1:{port}/v1"),
            dir,
        }
    }

    /// Every request it answered: the messages, the model's words, token counts, seconds.
    pub fn requests(&self) -> Vec<Value> {
        lines(&self.dir.path().join("requests.jsonl"))
    }
}

impl Drop for LlamaServer {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The summary of a run that played and ended cleanly (0: the goal met; 1: an end without it;
/// 2 would be a run that could not be played), saying why it ended.
fn ended_with_its_reason(output: &std::process::Output) -> Value {
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        matches!(output.status.code(), Some(0 | 1)),
        "exit {:?}: {stderr}",
        output.status.code()
    );
    let summary: Value = serde_json::from_slice(&output.stdout)
        .unwrap_or_else(|err| panic!("no summary ({err}): {stderr}"));
    assert!(
        summary["ended"]
            .as_str()
            .is_some_and(|ended| !ended.is_empty()),
        "{summary:#}"
    );
    summary
}

#[test]
fn gemma_through_llama_cpp_plans_for_the_agent_and_the_run_ends_with_its_reason() {
    let llama = LlamaServer::start(&gemma());
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("trace.jsonl");
    let output = Command::new(env!("CARGO_BIN_EXE_odyssey"))
        .args([
            "run",
            "--goal",
            "craft a crafting table",
            "--max-iterations",
            "2",
        ])
        .args([
            "--llm-url",
            &llama.url,
            "--model",
            "gemma-3-270m",
            "--llm-timeout",
            "300",
        ])
        .args(["--llm-retries", "0", "--trace", trace.to_str().unwrap()])
        .output()
        .unwrap();
    let summary = ended_with_its_reason(&output);
    assert!(summary["llm_calls"].as_u64().unwrap() >= 1, "{summary:#}");

    // Every answer in the trace is the model's, as llama.cpp gave it.
    let traced = lines(&trace);
    let exchanges: Vec<Value> = traced
        .iter()
        .filter(|line| line["event"] == "iteration")
        .flat_map(|line| line["exchanges"].as_array().cloned().unwrap_or_default())
        .collect();
    // Every question got the model's words (an answer that is not JSON still counts): an
    // exchange without them is the server failing, as a sequence it had not taken back did.
    for exchange in &exchanges {
        assert!(
            exchange["answers"]
                .as_array()
                .is_some_and(|answers| !answers.is_empty()),
            "unanswered: {}",
            exchange["error"]
        );
    }
    let answers: Vec<String> = exchanges
        .iter()
        .flat_map(|exchange| exchange["answers"].as_array().cloned().unwrap_or_default())
        .filter_map(|answer| answer.as_str().map(str::to_string))
        .collect();
    let served = llama.requests();
    assert!(!answers.is_empty(), "{traced:#?}");
    let contents: Vec<&str> = served
        .iter()
        .filter_map(|request| request["content"].as_str())
        .collect();
    for answer in &answers {
        assert!(
            contents.contains(&answer.as_str()),
            "{answer:?} was not served"
        );
    }
    assert!(
        served
            .iter()
            .all(|request| request["usage"]["completion_tokens"].as_u64() > Some(0))
    );
    let planner_prompt = served[0]["messages"].to_string();
    assert!(
        planner_prompt.contains("craft a crafting table"),
        "{planner_prompt}"
    );
    assert_eq!(traced.last().unwrap()["event"], "end");
}

/// The same goal with the model inside odyssey (`--llm-model`): the planner's plan generated,
/// the actor's skill and the critic's verdict scored among their options, every answer in the
/// trace.
#[test]
fn gemma_inside_odyssey_plans_chooses_and_judges_and_the_run_ends_with_its_reason() {
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("trace.jsonl");
    let output = Command::new(env!("CARGO_BIN_EXE_odyssey"))
        .args([
            "run",
            "--goal",
            "craft a crafting table",
            "--max-iterations",
            "1",
            "--task-timeout",
            "60",
        ])
        .arg("--llm-model")
        .arg(gemma())
        .args(["--trace", trace.to_str().unwrap()])
        // One core for the model, as llama.cpp gets in the test above.
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .unwrap();
    let summary = ended_with_its_reason(&output);
    assert_eq!(summary["model"], "Gemma 3 270m", "{summary:#}");
    let traced = lines(&trace);
    let exchanges: Vec<Value> = traced
        .iter()
        .filter(|line| line["event"] == "iteration")
        .flat_map(|line| line["exchanges"].as_array().cloned().unwrap_or_default())
        .collect();
    let of = |role: &str| -> Vec<&Value> {
        exchanges
            .iter()
            .filter(|exchange| exchange["role"] == role)
            .collect()
    };
    // The planner wrote its answer; when it could be read, the actor and the critic followed.
    let planner = of("planner");
    assert!(!planner.is_empty(), "{traced:#?}");
    assert!(
        planner[0]["answers"][0]
            .as_str()
            .is_some_and(|answer| !answer.is_empty()),
        "{:#}",
        planner[0]
    );
    let iteration = traced
        .iter()
        .find(|line| line["event"] == "iteration")
        .unwrap();
    if iteration["choice"].is_object() {
        let actor = of("actor");
        let scores = actor[0]["scores"].as_array().unwrap();
        let candidates: Vec<&str> = iteration["choice"]["candidates"]
            .as_array()
            .unwrap()
            .iter()
            .map(|candidate| candidate["skill"].as_str().unwrap())
            .collect();
        // Every shortlisted skill scored, and the chosen one the best of them.
        assert_eq!(scores.len(), candidates.len(), "{:#}", actor[0]);
        let best = scores
            .iter()
            .max_by(|a, b| {
                a["log_likelihood"]
                    .as_f64()
                    .unwrap()
                    .total_cmp(&b["log_likelihood"].as_f64().unwrap())
            })
            .unwrap();
        assert_eq!(
            best["option"], iteration["choice"]["skill"],
            "{iteration:#}"
        );
        let critic = of("critic");
        let verdict: Vec<&str> = critic[0]["scores"]
            .as_array()
            .unwrap()
            .iter()
            .map(|score| score["option"].as_str().unwrap())
            .collect();
        assert_eq!(verdict, ["true", "false"], "{:#}", critic[0]);
        assert!(iteration["verdict"]["model"].is_boolean(), "{iteration:#}");
    } else {
        assert!(iteration["skipped"].is_string(), "{iteration:#}");
    }
    assert_eq!(traced.last().unwrap()["event"], "end");
}
