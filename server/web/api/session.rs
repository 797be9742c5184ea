//! The browser's own session: the name it goes by (its id stays in the HttpOnly cookie).

use super::{ApiError, blocking, body_error, check_name, storage_error};
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::State;
use axum::extract::rejection::JsonRejection;
use axum::{Extension, Json};
use serde::Deserialize;
use serde_json::{Value, json};

/// `GET /api/session`: `{"display_name": ...}`, null until one is set.
pub async fn show(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Result<Json<Value>, ApiError> {
    let store = state.store.clone();
    let name = blocking(move || store.display_name(&session.0).map_err(storage_error)).await?;
    Ok(Json(json!({ "display_name": name })))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Naming {
    display_name: String,
}

/// `PUT /api/session` `{"display_name": ...}`: the name the session goes by.
pub async fn name(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    body: Result<Json<Naming>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(Naming { display_name }) = body.map_err(body_error)?;
    check_name("display_name", &display_name)?;
    let (store, named) = (state.store.clone(), display_name.clone());
    blocking(move || {
        store
            .set_display_name(&session.0, &named)
            .map_err(storage_error)
    })
    .await?;
    Ok(Json(json!({ "display_name": display_name })))
}
