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
const SCRIPT: &str = include_str!("../../inspector/app.js");
const STYLE: &str = include_str!("../../inspector/style.css");

pub(super) fn spawn(listener: tokio::net::TcpListener, inspector: Inspector) {
    let app = axum::Router::new()
        .route(
            "/",
            get(|| async { page(INDEX, "text/html; charset=utf-8") }),
        )
        .route(
            "/app.js",
            get(|| async { page(SCRIPT, "text/javascript; charset=utf-8") }),
        )
        .route(
            "/style.css",
            get(|| async { page(STYLE, "text/css; charset=utf-8") }),
        )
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

/// With a token, every request must carry it; without one, only loopback peers are served.
async fn guard(
    State(inspector): State<Inspector>,
    ConnectInfo(peer): ConnectInfo<SocketAddr>,
    Query(query): Query<TokenQuery>,
    request: Request,
    next: Next,
) -> Response {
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

async fn graph_json(State(inspector): State<Inspector>) -> Response {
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

async fn events(State(inspector): State<Inspector>, upgrade: WebSocketUpgrade) -> Response {
    upgrade.on_upgrade(move |socket| viewer(socket, inspector))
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
