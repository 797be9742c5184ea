//! A viewer's WebSocket: the run's events out, controls in. A viewer that falls behind skips
//! animation frames but is sent every metric it missed from the run's history.

use super::api::runs::ControlRequest;
use crate::runs::Run;
use crate::web::AppState;
use crate::web::session::Session;
use axum::Extension;
use axum::extract::ws::{Message, WebSocket, WebSocketUpgrade};
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde_json::json;
use std::sync::Arc;

/// A socket whose incoming messages (and frames) are at most `MAX_SOCKET_MESSAGE` bytes: a
/// larger one closes it.
pub(super) fn limited(ws: WebSocketUpgrade) -> WebSocketUpgrade {
    let max = crate::runs::budget::MAX_SOCKET_MESSAGE;
    ws.max_message_size(max).max_frame_size(max)
}

/// The session's run, over a socket; another session's is not found.
pub async fn run_socket(
    ws: WebSocketUpgrade,
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(id): Path<String>,
) -> Response {
    match state.runs.get_owned(&id, &session.0) {
        Some(run) => {
            limited(ws).on_upgrade(move |socket| serve_viewer(socket, run, Steering::Owner))
        }
        None => not_found(&format!("no run '{id}'")),
    }
}

/// The run the instructor shows the class, to anybody, to watch and not to steer.
pub async fn shown_run_socket(ws: WebSocketUpgrade, State(state): State<AppState>) -> Response {
    match state.classroom.shown(&state.runs) {
        Some(run) => {
            limited(ws).on_upgrade(move |socket| serve_viewer(socket, run, Steering::Watcher))
        }
        None => not_found("no run is being shown to the class"),
    }
}

fn not_found(error: &str) -> Response {
    (StatusCode::NOT_FOUND, axum::Json(json!({ "error": error }))).into_response()
}

/// Whether a viewer's controls are applied: its owner's are; the class following the
/// instructor's run only watches.
#[derive(Clone, Copy, PartialEq)]
enum Steering {
    Owner,
    Watcher,
}

async fn serve_viewer(mut socket: WebSocket, run: Arc<Run>, steering: Steering) {
    // Subscribe before reading the history, so nothing falls between the two.
    let mut viewer = run.hub().subscribe();
    let mut opening = vec![Arc::<str>::from(run.hello())];
    opening.extend(viewer.opening());
    // Last, the state now: a viewer of a run that already ended learns so without waiting.
    opening.push(run.state_event().into());
    if send_all(&mut socket, opening).await.is_err() {
        return;
    }
    loop {
        tokio::select! {
            batch = viewer.next() => {
                let Some(batch) = batch else { return };
                if send_all(&mut socket, batch).await.is_err() {
                    return;
                }
            }
            message = socket.recv() => {
                let reply = match message {
                    Some(Ok(Message::Text(_))) if steering == Steering::Watcher => json!({
                        "type": "error",
                        "message": "this is the run your instructor is showing: you can follow it, not steer it",
                    })
                    .to_string(),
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

async fn send_all(socket: &mut WebSocket, texts: Vec<Arc<str>>) -> Result<(), axum::Error> {
    for text in texts {
        socket.send(Message::Text(text.as_ref().into())).await?;
    }
    Ok(())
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
