//! `POST /api/theory/{lab}`: an exact theory lab's figures, the same JSON as `policylab theory`.
//! The computation runs on a blocking thread, off the async runtime.

use super::{ApiError, body_error};
use crate::error::FieldError;
use crate::runs::catalogue::{find_map, parse_map};
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::{Extension, Json};
use labs::env::gridworld::{GridLayout, GridMap};
use labs::params::ParamValues;
use labs::theory::TheoryLab;
use serde::Deserialize;
use serde_json::{Value, json};
use std::collections::BTreeMap;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComputeRequest {
    /// A shipped or saved map's name.
    #[serde(default)]
    map: Option<String>,
    /// A map as text (takes precedence over `map`).
    #[serde(default)]
    map_text: Option<String>,
    #[serde(default)]
    pub(super) params: BTreeMap<String, f64>,
    /// A lab on state features (apprenticeship learning): onehot, coords or celltype.
    #[serde(default)]
    pub(super) features: Option<String>,
    #[serde(default)]
    pub(super) seed: u64,
}

fn lab_named(name: &str) -> Result<TheoryLab, FieldError> {
    TheoryLab::parse(name).map_err(|e| {
        let names = TheoryLab::ALL.map(TheoryLab::name).join(", ");
        FieldError::new("lab", json!(name), names, e)
    })
}

pub(super) fn map_of(
    state: &AppState,
    session: &Session,
    request: &ComputeRequest,
) -> Result<GridMap, FieldError> {
    if let Some(text) = &request.map_text {
        return parse_map("map_text", text);
    }
    let saved = |name: &str| super::maps::saved_map(&state.store, session, name);
    find_map(request.map.as_deref().unwrap_or("small"), &saved)
}

pub async fn compute(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(name): Path<String>,
    body: Result<Json<ComputeRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let lab = lab_named(&name)?;
    let Json(request) = body.map_err(body_error)?;
    let params = params_of(lab.schema(), &request.params)?;
    let map = lab
        .needs_map()
        .then(|| map_of(&state, &session, &request))
        .transpose()?;
    let seed = request.seed;
    off_the_runtime(move || {
        let layout = map.map(GridLayout::new);
        lab.compute(layout.as_ref(), &params, seed)
    })
    .await
}

/// The lab's defaults with the request's parameters set, or the first one that is wrong.
pub(super) fn params_of(
    schema: Vec<labs::params::ParamSpec>,
    given: &BTreeMap<String, f64>,
) -> Result<ParamValues, FieldError> {
    let mut params = ParamValues::defaults(schema);
    for (name, &value) in given {
        params
            .set(name, value)
            .map_err(|e| FieldError::from_param(name, value, e, &params))?;
    }
    Ok(params)
}

/// A computation on a blocking thread; its refusal is an error of the parameters.
pub(super) async fn off_the_runtime(
    compute: impl FnOnce() -> Result<Value, String> + Send + 'static,
) -> Result<Json<Value>, ApiError> {
    let figures = tokio::task::spawn_blocking(compute)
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
