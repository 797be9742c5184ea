//! Presets: the shipped ones of each lab and those users saved.

use super::{ApiError, blocking, body_error, check_name, storage_error};
use crate::error::FieldError;
use crate::runs::registry;
use crate::store::Preset;
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::{Extension, Json};
use serde::Deserialize;
use serde_json::{Value, json};

/// The presets the registry ships with `lab`.
fn builtin(lab: &str) -> Vec<Preset> {
    let shipped = registry::lab(lab)
        .and_then(|spec| spec.presets)
        .unwrap_or_default();
    shipped
        .iter()
        .map(|preset| Preset {
            lab: lab.into(),
            name: preset.name.into(),
            query: preset.query.into(),
            builtin: true,
        })
        .collect()
}

/// The labs whose pages have a preset bar, where presets can be saved.
fn labs_with_presets() -> Vec<&'static str> {
    registry::LABS
        .iter()
        .filter(|lab| lab.presets.is_some())
        .map(|lab| lab.name)
        .collect()
}

fn check_lab(lab: &str) -> Result<(), FieldError> {
    let labs = labs_with_presets();
    if labs.contains(&lab) {
        Ok(())
    } else {
        Err(FieldError::new(
            "lab",
            json!(lab),
            labs.join(", "),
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
    let mut presets = builtin(&lab);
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
