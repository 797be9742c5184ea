//! `POST /api/irl/apprenticeship`: apprenticeship learning by projection on a map, the same JSON
//! as `policylab apprenticeship`. (MaxEnt IRL trains as a run, `algo: "irl"`.)

use super::theory::{ComputeRequest, map_of, off_the_runtime, params_of};
use super::{ApiError, body_error};
use crate::error::FieldError;
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::State;
use axum::extract::rejection::JsonRejection;
use axum::{Extension, Json};
use labs::env::gridworld::GridLayout;
use labs::irl::lab::{FeatureSet, apprenticeship, apprenticeship_schema};
use serde_json::{Value, json};

pub async fn compute(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    body: Result<Json<ComputeRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(request) = body.map_err(body_error)?;
    let params = params_of(apprenticeship_schema(), &request.params)?;
    let name = request.features.as_deref().unwrap_or("onehot");
    let features = FeatureSet::parse(name)
        .map_err(|e| FieldError::new("features", json!(name), FeatureSet::NAMES, e))?;
    let layout = GridLayout::new(map_of(&state, &session, &request)?);
    let seed = request.seed;
    off_the_runtime(move || apprenticeship(&layout, features, None, &params, seed)).await
}
