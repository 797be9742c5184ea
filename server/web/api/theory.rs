//! `POST /api/theory/{lab}`: an exact theory lab's figures, the same JSON as `policylab theory`.
//! The computation runs on a blocking thread, off the async runtime.

use super::{ApiError, body_error};
use crate::runs::catalogue::{FieldError, find_map};
use crate::web::AppState;
use axum::Json;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use labs::env::gridworld::{GridLayout, GridMap};
use labs::params::ParamValues;
use labs::theory::TheoryLab;
use serde::Deserialize;
use serde_json::{Value, json};
use std::collections::BTreeMap;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TheoryRequest {
    /// A shipped or saved map's name.
    #[serde(default)]
    map: Option<String>,
    /// A map as text (takes precedence over `map`).
    #[serde(default)]
    map_text: Option<String>,
    #[serde(default)]
    params: BTreeMap<String, f64>,
    #[serde(default)]
    seed: u64,
}

fn lab_named(name: &str) -> Result<TheoryLab, FieldError> {
    TheoryLab::parse(name).map_err(|e| {
        let names = TheoryLab::ALL.map(TheoryLab::name).join(", ");
        FieldError::new("lab", json!(name), names, e)
    })
}

fn map_of(state: &AppState, request: &TheoryRequest) -> Result<GridMap, FieldError> {
    if let Some(text) = &request.map_text {
        return GridMap::parse(text).map_err(|e| {
            FieldError::new("map_text", json!(text), "a map of . # S G X", e.to_string())
        });
    }
    let saved = |name: &str| super::maps::saved_map(&state.store, name);
    find_map(request.map.as_deref().unwrap_or("small"), &saved)
}

pub async fn compute(
    State(state): State<AppState>,
    Path(name): Path<String>,
    body: Result<Json<TheoryRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let lab = lab_named(&name)?;
    let Json(request) = body.map_err(body_error)?;
    let mut params = ParamValues::defaults(lab.schema());
    for (name, &value) in &request.params {
        params
            .set(name, value)
            .map_err(|e| FieldError::from_param(name, value, e, &params))?;
    }
    let map = lab
        .needs_map()
        .then(|| map_of(&state, &request))
        .transpose()?;
    let seed = request.seed;
    let figures = tokio::task::spawn_blocking(move || {
        let layout = map.map(GridLayout::new);
        lab.compute(layout.as_ref(), &params, seed)
    })
    .await
    .map_err(|e| ApiError::Internal(format!("the computation stopped: {e}")))?
    .map_err(|e| {
        FieldError::new(
            "params",
            Value::Null,
            "parameters the lab can compute with",
            e,
        )
    })?;
    Ok(Json(figures))
}

/// `GET /api/theory/{lab}/schema`: the lab's parameters.
pub async fn schema(Path(name): Path<String>) -> Result<Json<Value>, ApiError> {
    let lab = lab_named(&name)?;
    Ok(Json(json!({ "lab": lab.name(), "params": lab.schema() })))
}
