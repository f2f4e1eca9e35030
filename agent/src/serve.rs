//! `odyssey serve`: one connected bot that runs skills on request, for as long as it is told,
//! with hot reload. Requests come on stdin, one per line (`run SKILL [ARGS...]`, `reload`,
//! `quit`), or in game from the configured operators (`odyssey run ...`, `odyssey reload`).
//! Everything that happens is printed as one JSON object per line.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use engine::Engine;
use protocol::Bot;
use serde::Serialize;
use tokio::io::AsyncBufReadExt;
use tokio::sync::mpsc;

use crate::bundled_server::World;
use crate::exec::{ExecError, parse_skill_arg};
use crate::inspector::{AgentEvent, InspectOptions, InspectedMode, ViewerRequest};
use crate::reload::{ReloadOutcome, Reloader};

/// What an operator types in chat before a request.
pub const CHAT_PREFIX: &str = "odyssey ";

#[derive(Clone, Debug)]
pub struct ServeOptions {
    pub server: Option<String>,
    pub world: World,
    pub username: String,
    pub auth: protocol::Auth,
    pub skills_dirs: Vec<PathBuf>,
    /// Reload when a file in the skill folders changes.
    pub watch: bool,
    /// Players whose chat requests are obeyed.
    pub operators: Vec<String>,
    pub time_limit: Duration,
    /// `exec --watch`: run this at the start and again after every reload that took.
    pub rerun: Option<(String, Vec<serde_json::Value>)>,
    pub inspect: Option<InspectOptions>,
}

enum Request {
    Run {
        skill: String,
        args: Vec<serde_json::Value>,
    },
    Reload {
        cause: String,
    },
    Quit,
    Invalid {
        line: String,
    },
}

#[derive(Serialize)]
#[serde(tag = "event", rename_all = "snake_case")]
enum Note<'a> {
    Ready {
        server: &'a str,
        username: &'a str,
        entity_id: i32,
        skills: usize,
        watching: bool,
        inspector: Option<String>,
    },
    Run {
        #[serde(flatten)]
        run: &'a engine::ResolvedRun,
        entity_id: i32,
    },
    Invalid {
        line: &'a str,
        expected: &'a str,
    },
}

fn print(note: &impl Serialize) {
    println!("{}", serde_json::to_string(note).expect("notes serialise"));
}

fn parse(line: &str, cause: &str) -> Option<Request> {
    let mut words = line.split_whitespace();
    Some(match words.next()? {
        "run" => match words.next() {
            Some(skill) => Request::Run {
                skill: skill.to_string(),
                args: words.map(parse_skill_arg).collect(),
            },
            None => Request::Invalid {
                line: line.to_string(),
            },
        },
        "reload" => Request::Reload {
            cause: cause.to_string(),
        },
        "quit" => Request::Quit,
        _ => Request::Invalid {
            line: line.to_string(),
        },
    })
}

pub async fn serve(options: ServeOptions) -> Result<(), ExecError> {
    let library = crate::library::load(&options.skills_dirs)?;
    let (_bundled, address, bot) = crate::exec::connect(
        options.server.as_deref(),
        options.world,
        &options.username,
        &options.auth,
    )
    .await?;
    let skills = library.graph.library.skills.len();
    let engine = Arc::new(Engine::start(bot.clone(), library)?);
    let reloader = Reloader::new(engine.clone(), options.skills_dirs.clone());

    let (requests, mut incoming) = mpsc::unbounded_channel::<Request>();
    let _watcher = if options.watch {
        let requests = requests.clone();
        let on_change = move || {
            drop(requests.send(Request::Reload {
                cause: "watch".into(),
            }))
        };
        Some(crate::reload::watch(&options.skills_dirs, on_change).map_err(ExecError::Watch)?)
    } else {
        None
    };
    if let Some((skill, args)) = &options.rerun {
        let _ = requests.send(Request::Run {
            skill: skill.clone(),
            args: args.clone(),
        });
    }
    let inspector = crate::exec::inspect(
        options.inspect.as_ref(),
        InspectedMode::Serve,
        &options.username,
        &address,
        &engine,
        &bot,
    )
    .await?;
    if let Some(inspector) = &inspector {
        forward_viewers(inspector, requests.clone());
    }
    forward_stdin(requests.clone());
    forward_sighup(requests.clone());
    forward_operator_chat(&bot, options.operators.clone(), requests.clone());
    drop(requests);

    let entity_id = || bot.state().map(|state| state.entity_id).unwrap_or(-1);
    let inspector_url = inspector
        .as_ref()
        .map(|inspector| format!("http://{}/", inspector.address()));
    print(&Note::Ready {
        server: &address,
        username: &options.username,
        entity_id: entity_id(),
        skills,
        watching: options.watch,
        inspector: inspector_url,
    });
    while let Some(request) = incoming.recv().await {
        match request {
            Request::Run { skill, args } => {
                let run = engine
                    .run_resolved(&skill, args, options.time_limit)
                    .await?;
                print(&Note::Run {
                    run: &run,
                    entity_id: entity_id(),
                });
            }
            Request::Reload { cause } => {
                let outcome = reloader.reload(&cause).await;
                match &outcome {
                    ReloadOutcome::ReloadRejected { problems, .. } => {
                        tracing::error!(
                            "skill reload rejected; the last good library stays active:\n{}",
                            problems.join("\n")
                        )
                    }
                    ReloadOutcome::Reloaded { changed, .. } => {
                        tracing::info!("skills reloaded: {}", changed.join(", "))
                    }
                    ReloadOutcome::Unchanged { .. } => {}
                }
                print(&outcome);
                if let Some(inspector) = &inspector {
                    inspector.publish(&AgentEvent::reload(&outcome));
                }
                if let (ReloadOutcome::Reloaded { .. }, Some((skill, args))) =
                    (&outcome, &options.rerun)
                {
                    let run = engine
                        .run_resolved(skill, args.clone(), options.time_limit)
                        .await?;
                    print(&Note::Run {
                        run: &run,
                        entity_id: entity_id(),
                    });
                }
            }
            Request::Invalid { line } => print(&Note::Invalid {
                line: &line,
                expected: "run SKILL [ARGS...], reload or quit",
            }),
            Request::Quit => break,
        }
    }
    bot.disconnect();
    Ok(())
}

/// Viewers' `run` and `reload`, queued with the others.
fn forward_viewers(
    inspector: &crate::inspector::Inspector,
    requests: mpsc::UnboundedSender<Request>,
) {
    let (viewers, mut asked) = mpsc::unbounded_channel();
    inspector.take_requests(viewers);
    tokio::spawn(async move {
        while let Some(request) = asked.recv().await {
            let request = match request {
                ViewerRequest::Run { skill, args } => Request::Run { skill, args },
                ViewerRequest::Reload => Request::Reload {
                    cause: "viewer".into(),
                },
            };
            if requests.send(request).is_err() {
                return;
            }
        }
    });
}

/// Each stdin line is a request; the end of stdin is `quit`.
fn forward_stdin(requests: mpsc::UnboundedSender<Request>) {
    tokio::spawn(async move {
        let mut lines = tokio::io::BufReader::new(tokio::io::stdin()).lines();
        while let Ok(Some(line)) = lines.next_line().await {
            if let Some(request) = parse(&line, "stdin") {
                if requests.send(request).is_err() {
                    return;
                }
            }
        }
        let _ = requests.send(Request::Quit);
    });
}

fn forward_sighup(requests: mpsc::UnboundedSender<Request>) {
    let Ok(mut hangups) = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::hangup())
    else {
        return tracing::warn!("cannot listen for SIGHUP; reload through stdin or chat instead");
    };
    tokio::spawn(async move {
        while hangups.recv().await.is_some() {
            if requests
                .send(Request::Reload {
                    cause: "SIGHUP".into(),
                })
                .is_err()
            {
                return;
            }
        }
    });
}

/// `odyssey reload` / `odyssey run ...` in chat, from the configured operators only.
fn forward_operator_chat(
    bot: &Bot,
    operators: Vec<String>,
    requests: mpsc::UnboundedSender<Request>,
) {
    let mut chat = bot.subscribe_chat();
    tokio::spawn(async move {
        loop {
            let line = match chat.recv().await {
                Ok(line) => line,
                Err(tokio::sync::broadcast::error::RecvError::Lagged(_)) => continue,
                Err(tokio::sync::broadcast::error::RecvError::Closed) => return,
            };
            let Some(request) = line.message.strip_prefix(CHAT_PREFIX) else {
                continue;
            };
            match &line.username {
                Some(name) if operators.contains(name) => {
                    let cause = format!("chat from {name}");
                    if let Some(request) = parse(request, &cause)
                        && requests.send(request).is_err()
                    {
                        return;
                    }
                }
                Some(name) => tracing::warn!(
                    "ignoring `{}` from {name}, who is not an operator",
                    line.message
                ),
                None => {}
            }
        }
    });
}
