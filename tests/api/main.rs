//! The JSON API and the WebSocket of a run, against the real binary on a free port.

#[path = "../common/mod.rs"]
mod common;

use common::Server;
use futures_util::{SinkExt, StreamExt};
use reqwest::Method;
use serde_json::{Value, json};
use std::time::{Duration, Instant};
use tokio_tungstenite::tungstenite::Message;

mod compute;
mod homework;
mod instructor;
mod limits;
mod runs;
mod saved;
mod sessions;

/// A CartPole run that trains until it is stopped.
fn long_run() -> Value {
    json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 100_000_000}})
}

async fn send(socket: &mut common::Socket, message: Value) {
    socket
        .send(Message::Text(message.to_string().into()))
        .await
        .unwrap();
}

async fn next_of_type(socket: &mut common::Socket, kind: &str) -> Value {
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        let remaining = deadline.saturating_duration_since(Instant::now());
        let message = tokio::time::timeout(remaining, socket.next())
            .await
            .expect("an event in time")
            .unwrap()
            .unwrap();
        if let Message::Text(text) = message {
            let event: Value = serde_json::from_str(&text).unwrap();
            if event["type"] == kind {
                return event;
            }
        }
    }
}

/// Polls the run until `ready` holds of its summary (30 s at most).
async fn wait_until(
    server: &Server,
    id: &str,
    what: &str,
    ready: impl Fn(&Value) -> bool,
) -> Value {
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let (_, run) = server.get(&format!("/api/runs/{id}")).await;
        if ready(&run) {
            return run;
        }
        assert!(Instant::now() < deadline, "{id} never became {what}: {run}");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}
