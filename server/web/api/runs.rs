//! Runs: create, list, inspect, control and delete.

use super::{ApiError, blocking, body_error};
use crate::error::FieldError;
use crate::runs::catalogue::RunRequest;
use crate::runs::{Control, RunManager};
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::{Extension, Json};
use serde::Deserialize;
use serde_json::{Value, json};

pub async fn create_run(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    body: Result<Json<RunRequest>, JsonRejection>,
) -> Result<Response, ApiError> {
    let Json(request) = body.map_err(body_error)?;
    if let Some(why) = state.runs.refuse_another(&session.0) {
        return Err(ApiError::TooMany(why));
    }
    let (store, visitor) = (state.store.clone(), session.clone());
    let checked = request.clone();
    let mut config = blocking(move || {
        let saved = |name: &str| super::maps::saved_map(&store, &visitor, name);
        Ok(checked.validate(&saved)?)
    })
    .await?;
    if let Some(ids) = &request.demonstrations {
        config.learn_from(super::demonstrations::for_a_run(&state, &session, ids).await?)?;
    }
    let (runs, owner) = (state.runs.clone(), session.0.clone());
    // Building the job (its networks, its map's model) is work too.
    let run = blocking(move || {
        runs.create(config, &owner).map_err(|e| {
            FieldError::new(
                "params",
                Value::Null,
                "parameters the lab can run with",
                e.0,
            )
            .into()
        })
    })
    .await?;
    Ok((StatusCode::CREATED, Json(shown(&state.runs, &run))).into_response())
}

/// A run's summary, with how many runs wait ahead of it when it is queued.
fn shown(runs: &RunManager, run: &crate::runs::Run) -> Value {
    let mut summary = json!(run.summary());
    summary["queue_position"] = json!(runs.queue_position(run));
    summary
}

/// The session's runs.
pub async fn list_runs(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Json<Value> {
    let runs: Vec<Value> = state
        .runs
        .list_owned(&session.0)
        .iter()
        .map(|r| shown(&state.runs, r))
        .collect();
    Json(json!({ "runs": runs }))
}

/// The session's run `id`; another session's is not found, as one that never existed.
pub(super) fn find(
    runs: &RunManager,
    id: &str,
    session: &Session,
) -> Result<std::sync::Arc<crate::runs::Run>, ApiError> {
    runs.get_owned(id, &session.0)
        .ok_or_else(|| ApiError::NotFound(format!("run '{id}'")))
}

pub async fn get_run(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(id): Path<String>,
) -> Result<Json<Value>, ApiError> {
    let run = find(&state.runs, &id, &session)?;
    Ok(Json(shown(&state.runs, &run)))
}

pub async fn delete_run(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    state
        .runs
        .delete(&id, &session.0)
        .map(|_| StatusCode::NO_CONTENT)
        .ok_or_else(|| ApiError::NotFound(format!("run '{id}'")))
}

/// A control as JSON: `{"action": "pause" | "resume" | "step" | "stop"}`,
/// `{"action": "set", "name": ..., "value": ...}`, `{"action": "train_delay_ms", "value": ...}`,
/// `{"action": "animation_speed", "value": ...}`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlRequest {
    pub action: String,
    #[serde(default)]
    pub name: Option<String>,
    #[serde(default)]
    pub value: Option<f64>,
}

pub const ACTIONS: &str = "pause, resume, step, stop, set, train_delay_ms, animation_speed";

impl ControlRequest {
    pub fn to_control(&self) -> Result<Control, FieldError> {
        let value = || {
            self.value.filter(|v| v.is_finite()).ok_or_else(|| {
                FieldError::new(
                    "value",
                    json!(self.value),
                    "a finite number",
                    format!("'{}' needs a value", self.action),
                )
            })
        };
        Ok(match self.action.as_str() {
            "pause" => Control::Pause,
            "resume" => Control::Resume,
            "step" => Control::Step,
            "stop" => Control::Stop,
            "set" => {
                let name = self.name.clone().ok_or_else(|| {
                    FieldError::new(
                        "name",
                        Value::Null,
                        "a parameter name",
                        "'set' needs a name",
                    )
                })?;
                Control::Set {
                    name,
                    value: value()?,
                }
            }
            "train_delay_ms" => {
                Control::TrainDelay(crate::runs::catalogue::train_delay("value", value()?)?)
            }
            "animation_speed" => Control::AnimationSpeed(value()?),
            other => {
                return Err(FieldError::new(
                    "action",
                    json!(other),
                    ACTIONS,
                    format!("unknown action '{other}'"),
                ));
            }
        })
    }
}

pub async fn control_run(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(id): Path<String>,
    body: Result<Json<ControlRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let run = find(&state.runs, &id, &session)?;
    let Json(request) = body.map_err(body_error)?;
    run.control(request.to_control()?)?;
    Ok(Json(json!({ "ok": true, "action": request.action })))
}
