//! A viewer's WebSocket: the run's events out, controls in. A viewer that falls behind skips
//! animation frames but is sent every metric it missed from the run's history.

use crate::api::ControlRequest;
use crate::runs::Run;
use crate::web::AppState;
use axum::extract::ws::{Message, WebSocket, WebSocketUpgrade};
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde_json::json;
use std::sync::Arc;
use tokio::sync::broadcast::error::RecvError;

pub async fn run_socket(
    ws: WebSocketUpgrade,
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Response {
    match state.runs.get(&id) {
        Some(run) => ws.on_upgrade(move |socket| serve_viewer(socket, run)),
        None => (
            StatusCode::NOT_FOUND,
            axum::Json(json!({ "error": format!("no run '{id}'") })),
        )
            .into_response(),
    }
}

async fn serve_viewer(mut socket: WebSocket, run: Arc<Run>) {
    // Subscribe before reading the history, so nothing falls between the two.
    let mut events = run.subscribe();
    let mut metrics_sent = run.updates();
    let mut opening = vec![Arc::<str>::from(run.hello())];
    opening.extend(run.metrics_since(0));
    for text in opening {
        if socket
            .send(Message::Text(text.as_ref().into()))
            .await
            .is_err()
        {
            return;
        }
    }
    loop {
        tokio::select! {
            event = events.recv() => {
                let batch = match event {
                    Ok(event) => {
                        metrics_sent += usize::from(event.is_metrics);
                        vec![event.text]
                    }
                    Err(RecvError::Lagged(_)) => {
                        let missed = run.metrics_since(metrics_sent);
                        metrics_sent += missed.len();
                        missed
                    }
                    Err(RecvError::Closed) => return,
                };
                for text in batch {
                    if socket.send(Message::Text(text.as_ref().into())).await.is_err() {
                        return;
                    }
                }
            }
            message = socket.recv() => {
                let reply = match message {
                    Some(Ok(Message::Text(text))) => handle_control(&run, text.as_str()),
                    Some(Ok(Message::Close(_))) | None | Some(Err(_)) => return,
                    Some(Ok(_)) => continue,
                };
                if socket.send(Message::Text(reply.into())).await.is_err() {
                    return;
                }
            }
        }
    }
}

/// Applies a control sent by a viewer; the reply is an acknowledgement or an error, and the
/// connection stays up either way.
fn handle_control(run: &Run, text: &str) -> String {
    let request: ControlRequest = match serde_json::from_str(text) {
        Ok(request) => request,
        Err(e) => {
            return json!({ "type": "error", "message": format!("not a control message: {e}") })
                .to_string();
        }
    };
    match request.to_control().and_then(|control| run.control(control)) {
        Ok(()) => json!({ "type": "ack", "action": request.action, "name": request.name, "value": request.value }).to_string(),
        Err(error) => json!({ "type": "error", "message": error.error, "field": error.field, "allowed": error.allowed }).to_string(),
    }
}
