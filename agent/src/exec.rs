//! `odyssey exec`: connect, run one skill, report what happened as JSON.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use engine::{Engine, ResolvedRun};
use protocol::{Bot, ConnectOptions, ItemSlot};
use serde::Serialize;

use crate::bundled_server::{BundledServer, World};
use crate::inspector::{InspectOptions, InspectedMode, Inspector};

/// What `odyssey exec` needs to know.
#[derive(Clone, Debug)]
pub struct ExecRequest {
    pub skill: String,
    pub args: Vec<serde_json::Value>,
    /// `host:port`; `None` starts the bundled test server.
    pub server: Option<String>,
    /// The bundled server's world, when it is started.
    pub world: World,
    pub username: String,
    pub auth: protocol::Auth,
    pub skills_dirs: Vec<PathBuf>,
    pub time_limit: Duration,
    /// Run the skill's unmet prerequisites first, as the graph plans them.
    pub prerequisites: bool,
    pub inspect: Option<InspectOptions>,
}

/// The JSON report `odyssey exec` prints.
#[derive(Debug, Serialize)]
pub struct ExecReport {
    pub server: String,
    pub username: String,
    #[serde(flatten)]
    pub run: ResolvedRun,
    pub inventory_before: Vec<ItemSlot>,
    pub inventory_after: Vec<ItemSlot>,
    /// Seconds from the command's start to the skill's first line running.
    pub startup_seconds: f64,
}

#[derive(Debug, thiserror::Error)]
pub enum ExecError {
    #[error("cannot load skills: {0}")]
    Skills(#[from] engine::LoadError),
    #[error(transparent)]
    Engine(#[from] engine::EngineError),
    #[error(transparent)]
    Server(#[from] crate::bundled_server::ServerError),
    #[error(transparent)]
    Connection(#[from] protocol::ProtocolError),
    #[error("{0}")]
    Watch(String),
    #[error("cannot write the trace: {0}")]
    Trace(std::io::Error),
    #[error(transparent)]
    Inspect(#[from] crate::inspector::InspectError),
}

/// Parses one command-line skill argument: JSON when it is JSON (`3`, `true`, `"x"`, `[1]`),
/// otherwise the plain string (`oak_log`).
pub fn parse_skill_arg(raw: &str) -> serde_json::Value {
    serde_json::from_str(raw).unwrap_or_else(|_| serde_json::Value::String(raw.to_string()))
}

/// A bot connected to `server`, or to the bundled test server on `world` started for it
/// (kept running while the returned handle lives); with the address it connected to.
pub async fn connect(
    server: Option<&str>,
    world: World,
    username: &str,
    auth: &protocol::Auth,
) -> Result<(Option<BundledServer>, String, Arc<Bot>), ExecError> {
    let bundled = match server {
        Some(_) => None,
        None => {
            let start = move || BundledServer::start_in(&BundledServer::default_dir(), world);
            Some(
                tokio::task::spawn_blocking(start)
                    .await
                    .expect("server start task")?,
            )
        }
    };
    let address = server
        .map(str::to_string)
        .unwrap_or_else(|| bundled.as_ref().expect("started").address());
    let options = ConnectOptions {
        auth: auth.clone(),
        ..ConnectOptions::new(&address, username)
    };
    let bot = Arc::new(Bot::connect(options).await?);
    Ok((bundled, address, bot))
}

/// Loads the skills, connects, runs the skill and disconnects.
pub async fn exec(request: ExecRequest) -> Result<ExecReport, ExecError> {
    let started = Instant::now();
    let library = crate::library::load(&request.skills_dirs)?;
    let (_bundled, address, bot) = connect(
        request.server.as_deref(),
        request.world,
        &request.username,
        &request.auth,
    )
    .await?;
    let engine = Arc::new(Engine::start(bot.clone(), library)?);
    let _inspector = inspect(
        request.inspect.as_ref(),
        InspectedMode::Exec,
        &request.username,
        &address,
        &engine,
        &bot,
    )
    .await?;
    let inventory_before = bot.inventory()?;
    let startup_seconds = started.elapsed().as_secs_f64();
    let run = if request.prerequisites {
        engine
            .run_resolved(&request.skill, request.args.clone(), request.time_limit)
            .await?
    } else {
        let outcome = engine
            .run(&request.skill, request.args.clone(), request.time_limit)
            .await?;
        ResolvedRun {
            plan: None,
            prerequisites: Vec::new(),
            outcome,
        }
    };
    let inventory_after = bot.inventory().unwrap_or_default();
    bot.disconnect();
    Ok(ExecReport {
        server: address,
        username: request.username,
        run,
        inventory_before,
        inventory_after,
        startup_seconds,
    })
}

/// The inspector following `engine` and `bot`, when one was asked for.
pub async fn inspect(
    options: Option<&InspectOptions>,
    mode: InspectedMode,
    username: &str,
    address: &str,
    engine: &Arc<Engine>,
    bot: &Arc<Bot>,
) -> Result<Option<Inspector>, ExecError> {
    let Some(options) = options else {
        return Ok(None);
    };
    let inspector = Inspector::start(options, mode, username, address).await?;
    inspector.attach(engine.clone(), bot.clone());
    Ok(Some(inspector))
}

/// The item counts of a bot that connects to `server` for the moment it takes to read them.
pub async fn remote_inventory(server: &str, username: &str) -> Result<graph::Inventory, ExecError> {
    let bot = Bot::connect(ConnectOptions::new(server, username)).await?;
    let inventory = bot.inventory();
    bot.disconnect();
    Ok(inventory?
        .into_iter()
        .map(|slot| (slot.name, slot.count))
        .collect())
}
