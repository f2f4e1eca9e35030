//! A client for any OpenAI-compatible chat-completions endpoint (Ollama, vLLM, llama.cpp's
//! server, hosted APIs): a time limit per request, retries with backoff when the endpoint
//! times out, refuses the connection or answers 5xx/429, and JSON answers read tolerantly
//! (code fences, prose around the object, trailing commas), asked again once when they still
//! do not parse.

use std::time::Duration;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug)]
pub struct LlmConfig {
    /// Up to and including `/v1`, e.g. `http://127.0.0.1:11434/v1` for Ollama.
    pub base_url: String,
    pub model: String,
    /// The API key itself, read from the environment variable the user names.
    pub api_key: Option<String>,
    pub timeout: Duration,
    /// Tries after the first, for failures worth trying again.
    pub retries: u32,
    /// Waited before the first retry, doubled before each next one.
    pub backoff: Duration,
}

impl LlmConfig {
    /// Reads the key from `key_variable` when given (an unset variable is an error, named).
    pub fn new(
        base_url: &str,
        model: &str,
        key_variable: Option<&str>,
    ) -> Result<LlmConfig, LlmError> {
        let api_key = match key_variable {
            Some(name) => {
                Some(std::env::var(name).map_err(|_| LlmError::MissingKey(name.to_string()))?)
            }
            None => None,
        };
        Ok(LlmConfig {
            base_url: base_url.trim_end_matches('/').to_string(),
            model: model.to_string(),
            api_key,
            timeout: Duration::from_secs(120),
            retries: 3,
            backoff: Duration::from_secs(1),
        })
    }
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Message {
    pub role: String,
    pub content: String,
}

impl Message {
    pub fn system(content: impl Into<String>) -> Message {
        Message {
            role: "system".into(),
            content: content.into(),
        }
    }
    pub fn user(content: impl Into<String>) -> Message {
        Message {
            role: "user".into(),
            content: content.into(),
        }
    }
    pub fn assistant(content: impl Into<String>) -> Message {
        Message {
            role: "assistant".into(),
            content: content.into(),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum LlmError {
    #[error("the API key variable {0} is not set")]
    MissingKey(String),
    #[error("{url}: no answer within {timeout:?} (after {tries} tries)")]
    Timeout {
        url: String,
        timeout: Duration,
        tries: u32,
    },
    #[error("{url}: HTTP {status} (after {tries} tries): {body}")]
    Status {
        url: String,
        status: u16,
        body: String,
        tries: u32,
    },
    #[error("{url}: {message} (after {tries} tries)")]
    Transport {
        url: String,
        message: String,
        tries: u32,
    },
    #[error("{url}: the answer is not a chat completion: {message}")]
    Shape { url: String, message: String },
    #[error(
        "the model's answer is not the JSON asked for, twice: {message}; its last answer: {answer}"
    )]
    NotJson { message: String, answer: String },
}

pub struct LlmClient {
    http: reqwest::Client,
    config: LlmConfig,
}

/// A JSON answer read, with the model's words as they came (two when it was asked again).
#[derive(Clone, Debug)]
pub struct JsonAnswer<T> {
    pub value: T,
    pub answers: Vec<String>,
}

#[derive(Deserialize)]
struct Completion {
    choices: Vec<Choice>,
}

#[derive(Deserialize)]
struct Choice {
    message: Message,
}

impl LlmClient {
    pub fn new(config: LlmConfig) -> LlmClient {
        LlmClient {
            http: reqwest::Client::new(),
            config,
        }
    }

    pub fn model(&self) -> &str {
        &self.config.model
    }

    /// The model's answer to `messages`.
    pub async fn chat(&self, messages: &[Message]) -> Result<String, LlmError> {
        let url = format!("{}/chat/completions", self.config.base_url);
        let body = serde_json::json!({ "model": self.config.model, "messages": messages, "temperature": 0 });
        let mut wait = self.config.backoff;
        let mut tries = 0;
        loop {
            tries += 1;
            let mut request = self
                .http
                .post(&url)
                .timeout(self.config.timeout)
                .json(&body);
            if let Some(key) = &self.config.api_key {
                request = request.bearer_auth(key);
            }
            let failure = match request.send().await {
                Ok(response) if response.status().is_success() => {
                    let text = response.text().await.map_err(|err| LlmError::Transport {
                        url: url.clone(),
                        message: err.to_string(),
                        tries,
                    })?;
                    let completion: Completion =
                        serde_json::from_str(&text).map_err(|err| LlmError::Shape {
                            url: url.clone(),
                            message: err.to_string(),
                        })?;
                    return completion
                        .choices
                        .into_iter()
                        .next()
                        .map(|choice| choice.message.content)
                        .ok_or_else(|| LlmError::Shape {
                            url: url.clone(),
                            message: "no choices".into(),
                        });
                }
                Ok(response) => {
                    let status = response.status().as_u16();
                    let body = response.text().await.unwrap_or_default();
                    let error = LlmError::Status {
                        url: url.clone(),
                        status,
                        body: body.chars().take(300).collect(),
                        tries,
                    };
                    if status != 429 && status < 500 {
                        return Err(error);
                    }
                    error
                }
                Err(err) if err.is_timeout() => LlmError::Timeout {
                    url: url.clone(),
                    timeout: self.config.timeout,
                    tries,
                },
                Err(err) => LlmError::Transport {
                    url: url.clone(),
                    message: err.to_string(),
                    tries,
                },
            };
            if tries > self.config.retries {
                return Err(failure);
            }
            tracing::warn!("{failure}; trying again in {wait:?}");
            tokio::time::sleep(wait).await;
            wait *= 2;
        }
    }

    /// The model's answer read as JSON of type `T`; when it does not parse, the model is told
    /// what was wrong and asked once more.
    pub async fn chat_json<T: DeserializeOwned>(
        &self,
        messages: &[Message],
    ) -> Result<JsonAnswer<T>, LlmError> {
        let first = self.chat(messages).await?;
        let error = match parse_json(&first) {
            Ok(value) => {
                return Ok(JsonAnswer {
                    value,
                    answers: vec![first],
                });
            }
            Err(err) => err,
        };
        let mut again = messages.to_vec();
        again.push(Message::assistant(first.clone()));
        again.push(Message::user(format!(
            "That answer could not be read as the JSON asked for ({error}). Answer again with only the JSON."
        )));
        let second = self.chat(&again).await?;
        match parse_json(&second) {
            Ok(value) => Ok(JsonAnswer {
                value,
                answers: vec![first, second],
            }),
            Err(err) => Err(LlmError::NotJson {
                message: err.to_string(),
                answer: second,
            }),
        }
    }
}

/// Reads JSON the way models write it: inside a code fence or prose, with trailing commas.
pub fn parse_json<T: DeserializeOwned>(text: &str) -> Result<T, serde_json::Error> {
    let candidate = json_span(text).unwrap_or(text);
    serde_json::from_str(candidate).or_else(|first| {
        serde_json::from_str(&without_trailing_commas(candidate)).map_err(|_| first)
    })
}

/// The first balanced `{...}` or `[...]` in `text`, strings respected.
fn json_span(text: &str) -> Option<&str> {
    let start = text.find(['{', '['])?;
    let mut depth = 0;
    let mut in_string = false;
    let mut escaped = false;
    for (offset, c) in text[start..].char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' if in_string => escaped = true,
            '"' => in_string = !in_string,
            '{' | '[' if !in_string => depth += 1,
            '}' | ']' if !in_string => {
                depth -= 1;
                if depth == 0 {
                    return Some(&text[start..=start + offset]);
                }
            }
            _ => {}
        }
    }
    None
}

/// `[1, 2,]` as `[1, 2]`, outside strings.
fn without_trailing_commas(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut in_string = false;
    let mut escaped = false;
    let chars: Vec<char> = text.chars().collect();
    for (i, &c) in chars.iter().enumerate() {
        if in_string {
            if escaped {
                escaped = false;
            } else if c == '\\' {
                escaped = true;
            } else if c == '"' {
                in_string = false;
            }
        } else if c == '"' {
            in_string = true;
        } else if c == ','
            && chars[i + 1..]
                .iter()
                .find(|c| !c.is_whitespace())
                .is_some_and(|next| matches!(next, '}' | ']'))
        {
            continue;
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize, PartialEq)]
    struct Verdict {
        success: bool,
        critique: String,
    }

    #[test]
    fn json_is_found_in_fences_and_prose_and_forgiven_trailing_commas() {
        let want = Verdict {
            success: true,
            critique: "a {brace}, in text".into(),
        };
        for answer in [
            r#"{"success": true, "critique": "a {brace}, in text"}"#,
            "```json\n{\"success\": true, \"critique\": \"a {brace}, in text\",}\n```",
            "Here is my verdict:\n{\n  \"success\": true,\n  \"critique\": \"a {brace}, in text\",\n}\nHope it helps.",
        ] {
            assert_eq!(parse_json::<Verdict>(answer).unwrap(), want, "{answer}");
        }
        assert_eq!(
            parse_json::<Vec<String>>("plan: [\"a\", \"b\",]").unwrap(),
            ["a", "b"]
        );
        assert!(parse_json::<Verdict>("I think it worked.").is_err());
        assert_eq!(
            parse_json::<Vec<String>>(r#"["say \"hi,\"", "x",]"#).unwrap(),
            ["say \"hi,\"", "x"]
        );
    }

    /// An endpoint on a free port that answers each request with the next of `answers`
    /// (status, body); "hang" never answers.
    fn scripted(answers: Vec<(u16, String)>) -> String {
        use std::io::{Read, Write};
        let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        let url = format!("http://{}/v1", listener.local_addr().unwrap());
        std::thread::spawn(move || {
            for (status, body) in answers {
                let Ok((mut stream, _)) = listener.accept() else {
                    return;
                };
                let mut request = [0u8; 65536];
                let _ = stream.read(&mut request);
                if body == "hang" {
                    // Held open without an answer while the next requests are served.
                    std::thread::spawn(move || {
                        std::thread::sleep(Duration::from_secs(5));
                        drop(stream);
                    });
                    continue;
                }
                let reply = format!(
                    "HTTP/1.1 {status} X\r\ncontent-type: application/json\r\ncontent-length: {}\r\nconnection: close\r\n\r\n{body}",
                    body.len()
                );
                let _ = stream.write_all(reply.as_bytes());
            }
        });
        url
    }

    fn completion(content: &str) -> String {
        serde_json::json!({ "choices": [{ "message": { "role": "assistant", "content": content } }] }).to_string()
    }

    fn client(url: &str) -> LlmClient {
        let mut config = LlmConfig::new(url, "scripted", None).unwrap();
        config.timeout = Duration::from_millis(500);
        config.backoff = Duration::from_millis(10);
        config.retries = 2;
        LlmClient::new(config)
    }

    fn block_on<T>(future: impl std::future::Future<Output = T>) -> T {
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .unwrap()
            .block_on(future)
    }

    #[test]
    fn server_errors_and_timeouts_are_retried_then_reported() {
        let url = scripted(vec![
            (500, "{}".into()),
            (200, "hang".into()),
            (200, completion("ok")),
        ]);
        assert_eq!(
            block_on(client(&url).chat(&[Message::user("hi")])).unwrap(),
            "ok"
        );
        let url = scripted(vec![(503, "busy".into()); 3]);
        let error = block_on(client(&url).chat(&[Message::user("hi")])).unwrap_err();
        assert!(
            matches!(
                error,
                LlmError::Status {
                    status: 503,
                    tries: 3,
                    ..
                }
            ),
            "{error}"
        );
        let url = scripted(vec![(401, "no key".into())]);
        assert!(matches!(
            block_on(client(&url).chat(&[])).unwrap_err(),
            LlmError::Status {
                status: 401,
                tries: 1,
                ..
            }
        ));
    }

    #[test]
    fn an_answer_that_is_not_json_is_asked_for_once_more() {
        let url = scripted(vec![
            (200, completion("Sure! It went well.")),
            (
                200,
                completion("{\"success\": false, \"critique\": \"no diamond\"}"),
            ),
        ]);
        let answer =
            block_on(client(&url).chat_json::<Verdict>(&[Message::user("judge")])).unwrap();
        assert_eq!(
            answer.value,
            Verdict {
                success: false,
                critique: "no diamond".into()
            }
        );
        assert_eq!(answer.answers.len(), 2);
        let url = scripted(vec![(200, completion("no")), (200, completion("still no"))]);
        let error = block_on(client(&url).chat_json::<Verdict>(&[])).unwrap_err();
        assert!(
            matches!(&error, LlmError::NotJson { answer, .. } if answer == "still no"),
            "{error}"
        );
    }
}
