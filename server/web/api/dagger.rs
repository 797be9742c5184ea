//! DAgger with the student as the expert: `POST /api/dagger` starts a session from saved
//! demonstrations, `GET /api/dagger/{id}` shows it (its finished rounds and the next state to
//! label), `POST /api/dagger/{id}/labels` saves one answer (synced before the reply) and, when it
//! completes a round, retrains the learner and asks about the next round's states. The rounds
//! are `runs::student_dagger`'s; these handlers translate.

use super::demonstrations::for_a_run;
use super::{ApiError, blocking, body_error};
use crate::runs::student_dagger::{self, DaggerError, Label, Start};
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::{Extension, Json};
use serde::Deserialize;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::sync::Arc;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NewSession {
    /// Saved demonstrations (ids), all of one environment and map: round 1.
    demonstrations: Vec<i64>,
    #[serde(default)]
    params: BTreeMap<String, f64>,
    #[serde(default)]
    seed: u64,
}

impl From<DaggerError> for ApiError {
    fn from(error: DaggerError) -> Self {
        match error {
            DaggerError::BadInput(field) => ApiError::BadRequest(field),
            DaggerError::NotFound(id) => ApiError::NotFound(format!("DAgger session {id}")),
            DaggerError::Conflict(why) => ApiError::Conflict(why),
            DaggerError::Store(error) => error.into(),
            DaggerError::Failed(why) => ApiError::Internal(why),
        }
    }
}

/// `POST /api/dagger`: a session from saved demonstrations, with round 1 (behavioral cloning
/// of them) reported and round 2's states to label.
pub async fn create(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
    body: Result<Json<NewSession>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(request) = body.map_err(body_error)?;
    let demonstrations = for_a_run(&state, &visitor, &request.demonstrations).await?;
    let env = demonstrations.env.clone().unwrap_or_default();
    let params = student_dagger::params_for(env == "gridworld", &request.params)?;
    let (store, runs) = (Arc::clone(&state.store), Arc::clone(&state.runs));
    let shown = blocking(move || {
        let start = Start {
            owner: &visitor.0,
            env: &env,
            map_name: demonstrations.file["map"].as_str(),
            map_text: demonstrations.map_text.as_deref(),
            demonstrations: demonstrations.trajectories.clone(),
            ids: json!(request.demonstrations),
            params,
            seed: request.seed,
        };
        let id = student_dagger::start(&store, runs.session_recording(), start)?;
        Ok(student_dagger::view(&store, &visitor.0, id)?)
    })
    .await?;
    Ok(Json(shown))
}

/// `GET /api/dagger/{id}`.
pub async fn show(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
    Path(id): Path<i64>,
) -> Result<Json<Value>, ApiError> {
    let store = Arc::clone(&state.store);
    let shown = blocking(move || Ok(student_dagger::view(&store, &visitor.0, id)?)).await?;
    Ok(Json(shown))
}

/// `GET /api/dagger/{id}/export`: the session as a file `policylab dagger --student FILE`
/// replays.
pub async fn export(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
    Path(id): Path<i64>,
) -> Result<Json<Value>, ApiError> {
    let store = Arc::clone(&state.store);
    let file = blocking(move || Ok(student_dagger::export(&store, &visitor.0, id)?)).await?;
    Ok(Json(file))
}

/// `GET /api/dagger`: the requesting session's DAgger sessions, newest first.
pub async fn list(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
) -> Result<Json<Value>, ApiError> {
    let store = Arc::clone(&state.store);
    let sessions = blocking(move || Ok(store.dagger_sessions(&visitor.0)?)).await?;
    Ok(Json(json!({ "sessions": sessions })))
}

/// `POST /api/dagger/{id}/labels`: one answer, saved before the reply; the round's last answer
/// also retrains and measures the learner and asks about the next round.
pub async fn label(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
    Path(id): Path<i64>,
    body: Result<Json<Label>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(label) = body.map_err(body_error)?;
    let (store, runs) = (Arc::clone(&state.store), Arc::clone(&state.runs));
    let shown = blocking(move || {
        student_dagger::label(&store, runs.session_recording(), &visitor.0, id, &label)?;
        Ok(student_dagger::view(&store, &visitor.0, id)?)
    })
    .await?;
    Ok(Json(shown))
}
