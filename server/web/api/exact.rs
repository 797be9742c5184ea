//! The exact labs, each answered in one request with the same JSON as its command:
//! `POST /api/theory/{lab}` (is, surrogate, gae-bias, clip), `POST /api/imitation/compounding`
//! and `POST /api/irl/apprenticeship`. (Behavioral cloning, DAgger, MaxEnt IRL and GAIL train
//! as runs, `/api/runs`.) The computation runs on a blocking thread, off the async runtime.

use super::{ApiError, blocking, body_error, storage_error};
use crate::error::FieldError;
use crate::runs::catalogue::{find_map, parse_map, with_params};
use crate::runs::exact_recording::{self, Asked, RecordError};
use crate::runs::registry::ExactLab;
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::{Extension, Json};
use labs::env::gridworld::{GridLayout, GridMap};
use labs::imitation::lab::ImitationLab;
use labs::irl::lab::{APPRENTICESHIP_OPENING, FeatureSet};
use labs::theory::TheoryLab;
use serde::Deserialize;
use serde_json::{Value, json};
use std::collections::BTreeMap;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComputeRequest {
    /// A shipped or saved map's name (none: the lab's own).
    #[serde(default)]
    map: Option<String>,
    /// A map as text (takes precedence over `map`).
    #[serde(default)]
    map_text: Option<String>,
    #[serde(default)]
    params: BTreeMap<String, f64>,
    /// A lab on state features (apprenticeship learning): onehot, coords or celltype.
    #[serde(default)]
    features: Option<String>,
    #[serde(default)]
    seed: u64,
}

fn theory_lab_named(name: &str) -> Result<TheoryLab, FieldError> {
    TheoryLab::parse(name).map_err(|e| {
        let names = TheoryLab::ALL.map(TheoryLab::name).join(", ");
        FieldError::new("lab", json!(name), names, e)
    })
}

fn map_of(
    state: &AppState,
    session: &Session,
    lab: ExactLab,
    request: &ComputeRequest,
) -> Result<GridMap, FieldError> {
    if let Some(text) = &request.map_text {
        return parse_map("map_text", text);
    }
    let saved = |name: &str| super::maps::saved_map(&state.store, session, name);
    find_map(request.map.as_deref().unwrap_or(lab.default_map()), &saved)
}

/// `lab`'s figures for the request, computed on a blocking thread; the engine's refusal is an
/// error of the parameters.
async fn compute(
    lab: ExactLab,
    state: &AppState,
    session: &Session,
    body: Result<Json<ComputeRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(request) = body.map_err(body_error)?;
    Ok(Json(answer(lab, state, session, &request).await?.0))
}

/// `lab`'s answer to `request`, and the map it was computed on.
async fn answer(
    lab: ExactLab,
    state: &AppState,
    session: &Session,
    request: &ComputeRequest,
) -> Result<(Value, Option<GridMap>), ApiError> {
    let params = with_params(lab.schema(), &request.params)?;
    let map = lab
        .needs_map()
        .then(|| map_of(state, session, lab, request))
        .transpose()?;
    let features = request
        .features
        .as_deref()
        .filter(|_| lab.takes_features())
        .unwrap_or(APPRENTICESHIP_OPENING.features);
    let features = FeatureSet::parse(features)
        .map_err(|e| FieldError::new("features", json!(features), FeatureSet::NAMES, e))?;
    let (seed, grid) = (request.seed, map.clone());
    let figures = tokio::task::spawn_blocking(move || {
        let layout = grid.map(GridLayout::new);
        lab.compute(layout.as_ref(), features, &params, seed)
    })
    .await
    .map_err(|e| ApiError::Internal(format!("the computation stopped: {e}")))?
    .map_err(|refused| {
        let allowed = "parameters the lab can compute with";
        FieldError::new("params", Value::Null, allowed, refused.0)
    })?;
    Ok((figures, map))
}

/// `POST /api/recordings/exact/{lab}`: the lab's answer to the request (the page's, the same
/// body as the lab's own endpoint) recorded for Rerun and listed with the runs' recordings; its
/// entry, with the key that opens it in the viewer.
pub async fn record(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(name): Path<String>,
    body: Result<Json<ComputeRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let recorded = exact_recording::recorded_names();
    let lab = ExactLab::named(&name)
        .filter(|&lab| exact_recording::is_recorded(lab))
        .ok_or_else(|| {
            let why = format!("'{name}' is not an exact lab whose answers are recorded");
            FieldError::new("lab", json!(name), &recorded, why)
        })?;
    let Json(request) = body.map_err(body_error)?;
    let target = state
        .runs
        .recording()
        .cloned()
        .ok_or_else(|| ApiError::Conflict("this server keeps no recordings".into()))?;
    let (answer, map) = answer(lab, &state, &session, &request).await?;
    let config = json!({
        "lab": lab.name(),
        "map": lab.needs_map().then(|| request.map.as_deref().unwrap_or(lab.default_map())),
        "params": request.params,
        "features": request.features,
        "seed": request.seed,
    });
    let store = state.store.clone();
    let entry = blocking(move || {
        let asked = Asked {
            owner: &session.0,
            lab,
            grid: map.as_ref(),
            config: &config,
            seed: request.seed,
        };
        let id =
            exact_recording::record(&store, &target, &asked, &answer).map_err(|e| match e {
                RecordError::NotRecorded(why) => {
                    FieldError::new("lab", json!(lab.name()), recorded, why).into()
                }
                RecordError::Store(e) => storage_error(e),
                RecordError::Recording(e) => {
                    ApiError::Internal(format!("the recording failed: {e}"))
                }
            })?;
        let entries = store.recordings(&session.0).map_err(storage_error)?;
        let entry = entries.into_iter().find(|e| e.id == id);
        Ok(json!({ "recording": entry }))
    })
    .await?;
    Ok(Json(entry))
}

/// `POST /api/theory/{lab}`.
pub async fn theory(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(name): Path<String>,
    body: Result<Json<ComputeRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let lab = ExactLab::Theory(theory_lab_named(&name)?);
    compute(lab, &state, &session, body).await
}

/// `POST /api/imitation/compounding`; BC and DAgger are runs.
pub async fn compounding(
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
    compute(ExactLab::Compounding, &state, &session, body).await
}

/// `POST /api/irl/apprenticeship`; MaxEnt IRL is a run.
pub async fn apprenticeship(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    body: Result<Json<ComputeRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    compute(ExactLab::Apprenticeship, &state, &session, body).await
}

/// `GET /api/theory/{lab}/schema`: the lab's parameters.
pub async fn theory_schema(Path(name): Path<String>) -> Result<Json<Value>, ApiError> {
    let lab = theory_lab_named(&name)?;
    Ok(Json(json!({ "lab": lab.name(), "params": lab.schema() })))
}
