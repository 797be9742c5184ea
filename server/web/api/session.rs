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

/// `GET /api/session/bundle`: all of the session's work as one zip (runs with their commands,
/// recordings, demonstrations, maps and presets). Written to a temporary file, since recordings
/// can be large, and streamed from there.
pub async fn bundle(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Result<axum::response::Response, ApiError> {
    let (store, runs) = (state.store.clone(), state.runs.list_owned(&session.0));
    let target = state.runs.recording().cloned();
    let file = blocking(move || {
        let owned = store.owned_by(&session.0).map_err(storage_error)?;
        let demonstrations = owned
            .demonstrations
            .iter()
            .map(|d| {
                Ok((
                    d.id,
                    json!(super::demonstrations::to_file(vec![d.clone()])?),
                ))
            })
            .collect::<Result<Vec<_>, ApiError>>()?;
        let path =
            std::env::temp_dir().join(format!("policylab-bundle-{}.zip", crate::random_id()));
        let written = std::fs::File::create(&path)
            .map_err(|e| e.to_string())
            .and_then(|out| {
                let recording_path = |id: &str| match &target {
                    Some(target) => target.path_of(id),
                    None => std::path::PathBuf::new(),
                };
                crate::runs::export::session_bundle(
                    out,
                    &owned,
                    &demonstrations,
                    &runs,
                    &recording_path,
                )
                .map_err(|e| e.to_string())
            })
            .and_then(|()| std::fs::File::open(&path).map_err(|e| e.to_string()));
        // Open, the file is read to its end even once its name is gone.
        let _ = std::fs::remove_file(&path);
        written.map_err(|e| ApiError::Internal(format!("the bundle failed: {e}")))
    })
    .await?;
    let body = axum::body::Body::from_stream(tokio_util::io::ReaderStream::new(
        tokio::fs::File::from_std(file),
    ));
    Ok(super::attachment(
        "application/zip",
        "policylab-my-work.zip",
        body,
    ))
}
