//! `POST /api/imitation/compounding`: the compounding-error experiment on a map, the same JSON
//! as `policylab compounding`. Behavioral cloning and DAgger train as runs (`/api/runs`).

use super::ApiError;
use super::theory::{ComputeRequest, map_of, off_the_runtime, params_of};
use crate::error::FieldError;
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::{Extension, Json};
use labs::env::gridworld::GridLayout;
use labs::imitation::lab::{ImitationLab, Setting};
use serde_json::{Value, json};

pub async fn compute(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(name): Path<String>,
    body: Result<Json<ComputeRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let lab = ImitationLab::Compounding;
    if name != lab.name() {
        let error = format!("'{name}' is not computed here; bc and dagger train as runs");
        return Err(FieldError::new("lab", json!(name), lab.name(), error).into());
    }
    let Json(request) = body.map_err(super::body_error)?;
    let params = params_of(lab.schema(true), &request.params)?;
    let layout = GridLayout::new(map_of(&state, &session, &request)?);
    off_the_runtime(move || {
        let setting = Setting::Gridworld {
            layout: &layout,
            demonstrations: None,
        };
        lab.run(setting, &params, request.seed)
    })
    .await
}
