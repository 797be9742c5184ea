//! Presets: the shipped ones of each lab and those users saved.

use super::{ApiError, blocking, body_error, check_name, storage_error};
use crate::runs::catalogue::FieldError;
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::{Extension, Json};
use serde::Deserialize;
use serde_json::{Value, json};

fn check_lab(lab: &str) -> Result<(), FieldError> {
    if crate::store::presets::LABS_WITH_PRESETS.contains(&lab) {
        Ok(())
    } else {
        Err(FieldError::new(
            "lab",
            json!(lab),
            crate::store::presets::LABS_WITH_PRESETS.join(", "),
            format!("unknown lab '{lab}'"),
        ))
    }
}

pub async fn list_presets(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(lab): Path<String>,
) -> Result<Json<Value>, ApiError> {
    check_lab(&lab)?;
    let mut presets = crate::store::presets::builtin(&lab);
    let store = state.store.clone();
    let saved = blocking(move || store.presets(&session.0, &lab).map_err(storage_error)).await?;
    presets.extend(saved);
    Ok(Json(json!({ "presets": presets })))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavePreset {
    pub name: String,
    pub query: String,
}

pub async fn save_preset(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(lab): Path<String>,
    body: Result<Json<SavePreset>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    check_lab(&lab)?;
    let Json(preset) = body.map_err(body_error)?;
    check_name("name", &preset.name)?;
    if preset.query.len() > 4000 {
        return Err(FieldError::new(
            "query",
            json!(preset.query.len()),
            "at most 4000 characters",
            "the configuration is too long",
        )
        .into());
    }
    let store = state.store.clone();
    let name = preset.name.clone();
    blocking(move || {
        let query = preset.query.trim_start_matches('?');
        store
            .save_preset(&session.0, &lab, &preset.name, query)
            .map_err(storage_error)
    })
    .await?;
    Ok(Json(json!({ "saved": name })))
}
