//! Gridworld maps: the shipped ones and those users saved.

use super::{ApiError, blocking, body_error, check_name, storage_error};
use crate::error::FieldError;
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::{Extension, Json};
use serde::Deserialize;
use serde_json::{Value, json};

/// The shipped maps, then those the session sees saved: name, rows and whether it shipped.
pub fn all_maps(
    store: &crate::store::Store,
    session: &Session,
) -> Result<Vec<Value>, crate::store::StoreError> {
    let mut maps: Vec<Value> = labs::env::maps::NAMES
        .iter()
        .map(|&name| json!({ "name": name, "rows": labs::env::maps::named(name).expect("shipped").rows(), "builtin": true }))
        .collect();
    for (name, text) in store.maps(&session.0)? {
        let rows = labs::env::gridworld::GridMap::parse(&text)
            .map(|m| m.rows())
            .unwrap_or_default();
        maps.push(json!({ "name": name, "rows": rows, "text": text, "builtin": false }));
    }
    Ok(maps)
}

pub async fn list_maps(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Result<Json<Value>, ApiError> {
    let store = state.store.clone();
    let maps = blocking(move || all_maps(&store, &session).map_err(storage_error)).await?;
    Ok(Json(json!({ "maps": maps })))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SaveMap {
    pub text: String,
}

pub async fn save_map(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(name): Path<String>,
    body: Result<Json<SaveMap>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(SaveMap { text }) = body.map_err(body_error)?;
    check_name("name", &name)?;
    if labs::env::maps::named(&name).is_some() {
        return Err(FieldError::new(
            "name",
            json!(name),
            "a name that is not a shipped map's",
            "shipped maps cannot be replaced",
        )
        .into());
    }
    let store = state.store.clone();
    let saved = name.clone();
    blocking(move || {
        let map = crate::runs::catalogue::parse_map("text", &text)?;
        store
            .save_map(&session.0, &name, &map.to_text())
            .map_err(storage_error)
    })
    .await?;
    Ok(Json(json!({ "saved": saved })))
}

/// A map the session saved, as text for `find_map`, or what the name is not (in the words of
/// its error).
pub fn saved_map(
    store: &crate::store::Store,
    session: &Session,
    name: &str,
) -> Result<String, String> {
    match store.map(&session.0, name) {
        Ok(Some(text)) => Ok(text),
        Ok(None) => Err("a saved map".to_string()),
        Err(e) => Err(format!("readable from the database ({e})")),
    }
}
