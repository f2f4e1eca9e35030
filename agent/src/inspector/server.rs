//! The HTTP side: the page's files, the graph as JSON, and the WebSocket, behind the
//! loopback-or-token guard.

use std::net::SocketAddr;

use axum::extract::ws::{Message, WebSocket, WebSocketUpgrade};
use axum::extract::{ConnectInfo, Query, Request, State};
use axum::http::{StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use futures_util::{SinkExt, StreamExt};
use graph::{ExportFormat, Selection};
use tokio::sync::broadcast;

use super::{AgentEvent, Inspector};

const INDEX: &str = include_str!("../../inspector/index.html");
const STYLE: &str = include_str!("../../inspector/style.css");

/// One of the page's ES modules in agent/inspector/modules/: the path it is served at, and its
/// text.
macro_rules! module {
    ($file:literal) => {
        (
            concat!("/modules/", $file),
            include_str!(concat!("../../inspector/modules/", $file)),
        )
    };
}

/// The page's script, by the path it is served at: the entry index.html loads, then the ES
/// modules it imports. Each file of agent/inspector/modules/ must be here and in index.html's
/// import map as well (a test below checks both).
pub(super) const MODULES: &[(&str, &str)] = &[
    ("/app.js", include_str!("../../inspector/app.js")),
    module!("colors.js"),
    module!("connection.js"),
    module!("controls.js"),
    module!("dom.js"),
    module!("events.js"),
    module!("filter.js"),
    module!("format.js"),
    module!("graph-loading.js"),
    module!("graph.js"),
    module!("inventory.js"),
    module!("layout.js"),
    module!("log.js"),
    module!("model.js"),
    module!("plan.js"),
    module!("running.js"),
    module!("selection.js"),
    module!("state.js"),
    module!("summary.js"),
    module!("token.js"),
    module!("zoom.js"),
];

pub(super) fn spawn(listener: tokio::net::TcpListener, inspector: Inspector) {
    let mut app: axum::Router<Inspector> = axum::Router::new()
        .route(
            "/",
            get(|| async { page(INDEX, "text/html; charset=utf-8") }),
        )
        .route(
            "/style.css",
            get(|| async { page(STYLE, "text/css; charset=utf-8") }),
        );
    // A browser runs a module only when it comes with a JavaScript type.
    for &(path, script) in MODULES {
        app = app.route(
            path,
            get(move || async move { page(script, "text/javascript; charset=utf-8") }),
        );
    }
    let app = app
        .route("/graph.json", get(graph_json))
        .route("/events", get(events))
        .layer(axum::middleware::from_fn_with_state(
            inspector.clone(),
            guard,
        ))
        .with_state(inspector);
    tokio::spawn(async move {
        if let Err(err) = axum::serve(
            listener,
            app.into_make_service_with_connect_info::<SocketAddr>(),
        )
        .await
        {
            tracing::error!("the inspector stopped serving: {err}");
        }
    });
}

fn page(body: &'static str, content_type: &'static str) -> Response {
    (
        [
            (header::CONTENT_TYPE, content_type),
            (header::CACHE_CONTROL, "no-store"),
        ],
        body,
    )
        .into_response()
}

#[derive(serde::Deserialize)]
struct TokenQuery {
    token: Option<String>,
}

/// Whether `given` is the token, compared in constant time so that the time a refusal takes
/// says nothing of how much of a guess was right.
fn same_token(given: Option<&str>, token: &str) -> bool {
    use subtle::ConstantTimeEq;
    given.is_some_and(|given| bool::from(given.as_bytes().ct_eq(token.as_bytes())))
}

/// The `host:port` names the inspector's own page is reached by without a token: the
/// loopback names only, so that a site whose name is made to point at 127.0.0.1 (DNS
/// rebinding) is not taken for it.
fn loopback_hosts(address: SocketAddr) -> [String; 3] {
    let port = address.port();
    [
        format!("127.0.0.1:{port}"),
        format!("localhost:{port}"),
        format!("[::1]:{port}"),
    ]
}

/// Why a request's `Host` and `Origin` are refused, if they are. Browsers send `Origin` on
/// every WebSocket upgrade and cross-site request: only the inspector's own page and the
/// allowed origins pass, so a web page the user happens to open cannot read the bot's chat
/// or run skills. Requests without one (curl, scripts) go on to the token check.
fn refuse_site(
    address: SocketAddr,
    token: bool,
    allowed: &[String],
    host: Option<&str>,
    origin: Option<&str>,
) -> Option<String> {
    let own: Vec<String> = if token {
        // With a token any name may reach it (the token is the guard); its page's origin is
        // then the name it was reached by.
        host.into_iter().map(str::to_string).collect()
    } else {
        let hosts = loopback_hosts(address);
        if let Some(host) = host.filter(|host| !hosts.iter().any(|own| own == host)) {
            return Some(format!(
                "Host {host:?} is not this inspector's (it answers to {})",
                hosts.join(", ")
            ));
        }
        hosts.to_vec()
    };
    let origin = origin?;
    let own_page = own
        .iter()
        .any(|host| origin == format!("http://{host}") || origin == format!("https://{host}"));
    if own_page || allowed.iter().any(|allowed| allowed == origin) {
        return None;
    }
    Some(format!(
        "pages from {origin} may not use this inspector (allow them with --inspect-origin {origin})"
    ))
}

/// A request from another site is refused; with a token, every request must carry it;
/// without one, only loopback peers are served.
async fn guard(
    State(inspector): State<Inspector>,
    ConnectInfo(peer): ConnectInfo<SocketAddr>,
    Query(query): Query<TokenQuery>,
    request: Request,
    next: Next,
) -> Response {
    // In a block of its own: a borrow of the request (whose body is not Sync) must not live
    // across the await below.
    let refused = {
        let header_text = |name| {
            request
                .headers()
                .get(name)
                .and_then(|value| value.to_str().ok())
        };
        refuse_site(
            inspector.address,
            inspector.shared.token.is_some(),
            &inspector.shared.origins,
            header_text(header::HOST),
            header_text(header::ORIGIN),
        )
    };
    if let Some(why) = refused {
        tracing::warn!(
            "inspector: refused {} from {peer}: {why}",
            request.uri().path()
        );
        return (StatusCode::FORBIDDEN, format!("{why}\n")).into_response();
    }
    match &inspector.shared.token {
        Some(token) if !same_token(query.token.as_deref(), token) => (
            StatusCode::UNAUTHORIZED,
            "this inspector wants ?token=...\n",
        )
            .into_response(),
        None if !peer.ip().is_loopback() => (
            StatusCode::FORBIDDEN,
            "this inspector serves only loopback\n",
        )
            .into_response(),
        _ => next.run(request).await,
    }
}

/// `?bot=NAME`: which bot of the process a request is about (the first when none is named).
#[derive(serde::Deserialize)]
struct BotQuery {
    bot: Option<String>,
}

/// The inspector of the bot the request names, or the answer that there is no such bot.
fn picked(inspector: &Inspector, query: &BotQuery) -> Result<Inspector, Response> {
    inspector
        .pick(query.bot.as_deref())
        .map_err(|why| (StatusCode::NOT_FOUND, format!("{why}\n")).into_response())
}

async fn graph_json(State(inspector): State<Inspector>, Query(query): Query<BotQuery>) -> Response {
    let inspector = match picked(&inspector, &query) {
        Ok(inspector) => inspector,
        Err(refused) => return refused,
    };
    match inspector.engine() {
        Some(engine) => {
            let json = engine
                .library()
                .graph
                .export(ExportFormat::Json, &Selection::default());
            ([(header::CONTENT_TYPE, "application/json")], json).into_response()
        }
        None => (
            StatusCode::SERVICE_UNAVAILABLE,
            "no skills are loaded yet\n",
        )
            .into_response(),
    }
}

async fn events(
    State(inspector): State<Inspector>,
    Query(query): Query<BotQuery>,
    upgrade: WebSocketUpgrade,
) -> Response {
    match picked(&inspector, &query) {
        Ok(inspector) => upgrade.on_upgrade(move |socket| viewer(socket, inspector)),
        Err(refused) => refused,
    }
}

/// One viewer: its own hello, the latest events, then every event, and its commands answered. A viewer that
/// does not keep up misses events (and is told how many), it is never waited for.
async fn viewer(socket: WebSocket, inspector: Inspector) {
    let (replayed, mut events) = inspector.join();
    let (mut sink, mut incoming) = socket.split();
    for message in std::iter::once(inspector.hello()).chain(replayed) {
        if sink.send(Message::Text(message)).await.is_err() {
            return;
        }
    }
    loop {
        let outgoing = tokio::select! {
            event = events.recv() => match event {
                Ok(event) => event,
                Err(broadcast::error::RecvError::Lagged(count)) => super::stamped(&AgentEvent::Dropped { count }, 0),
                Err(broadcast::error::RecvError::Closed) => return,
            },
            message = incoming.next() => match message {
                Some(Ok(Message::Text(text))) => super::stamped(&inspector.command(&text), 0),
                Some(Ok(Message::Close(_))) | Some(Err(_)) | None => return,
                Some(Ok(_)) => continue,
            },
        };
        if sink.send(Message::Text(outgoing)).await.is_err() {
            return;
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_module_of_the_page_is_served_and_in_its_import_map() {
        use super::{INDEX, MODULES};
        let folder = concat!(env!("CARGO_MANIFEST_DIR"), "/inspector/modules");
        let mut files: Vec<String> = std::fs::read_dir(folder)
            .unwrap()
            .map(|entry| entry.unwrap().file_name().into_string().unwrap())
            .filter(|name| name.ends_with(".js"))
            .map(|name| format!("/modules/{name}"))
            .collect();
        files.sort();
        let mut served: Vec<String> = MODULES
            .iter()
            .map(|&(path, _)| path.to_string())
            .filter(|path| path != "/app.js")
            .collect();
        served.sort();
        assert_eq!(served, files, "MODULES and agent/inspector/modules/ differ");
        // Without its entry in the import map a module is fetched without the token, and refused.
        for path in &served {
            let name = path.strip_prefix("/modules/").unwrap();
            assert!(
                INDEX.contains(&format!("'{name}'")),
                "index.html's import map lacks {name}"
            );
        }
        for &(path, source) in MODULES {
            let folder = &path[..=path.rfind('/').unwrap()];
            for (at, _) in source.match_indices(" from './") {
                let rest = &source[at + " from './".len()..];
                let target = format!("{folder}{}", &rest[..rest.find('\'').unwrap()]);
                assert!(
                    MODULES.iter().any(|&(known, _)| known == target),
                    "{path} imports {target}, which is not served"
                );
            }
        }
    }

    #[test]
    fn only_the_inspector_s_own_page_and_allowed_origins_pass() {
        use super::refuse_site;
        let at: std::net::SocketAddr = "127.0.0.1:8080".parse().unwrap();
        let allowed = ["https://dash.example.org".to_string()];
        let passes = |host, origin| refuse_site(at, false, &allowed, host, origin).is_none();
        assert!(passes(Some("127.0.0.1:8080"), None), "a script");
        assert!(passes(None, None));
        assert!(passes(
            Some("localhost:8080"),
            Some("http://localhost:8080")
        ));
        assert!(passes(
            Some("127.0.0.1:8080"),
            Some("https://dash.example.org")
        ));
        assert!(!passes(
            Some("127.0.0.1:8080"),
            Some("https://evil.example")
        ));
        assert!(!passes(
            Some("127.0.0.1:8080"),
            Some("http://127.0.0.1:9999")
        ));
        assert!(
            !passes(Some("127.0.0.1:8080"), Some("null")),
            "a sandboxed frame"
        );
        assert!(
            !passes(Some("evil.example:8080"), Some("http://evil.example:8080")),
            "a rebound name is not the inspector's own"
        );
        // With a token the page may be reached by any name, and its own origin follows it.
        let open: std::net::SocketAddr = "0.0.0.0:8080".parse().unwrap();
        let passes_with_token =
            |host, origin| refuse_site(open, true, &[], Some(host), Some(origin)).is_none();
        assert!(passes_with_token("bot.lan:8080", "http://bot.lan:8080"));
        assert!(!passes_with_token("bot.lan:8080", "https://evil.example"));
    }

    #[test]
    fn only_the_whole_token_passes() {
        assert!(super::same_token(Some("s3cret-token"), "s3cret-token"));
        for wrong in [
            Some("s3cret-tokem"),
            Some("s3cret"),
            Some("s3cret-token!"),
            Some(""),
            None,
        ] {
            assert!(!super::same_token(wrong, "s3cret-token"), "{wrong:?}");
        }
    }
}
