//! Recordings: list, download, delete.

use super::{ApiError, blocking, storage_error};
use crate::error::FieldError;
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::{Path, Query, State};
use axum::http::StatusCode;
use axum::response::Response;
use axum::{Extension, Json};
use serde_json::{Value, json};

/// Recording ids are run ids: letters, digits and dashes, nothing that walks the file system.
fn recording_path(state: &AppState, id: &str) -> Result<std::path::PathBuf, ApiError> {
    let target = state
        .runs
        .recording()
        .ok_or_else(|| ApiError::NotFound("recordings on this server".into()))?;
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_alphanumeric() || c == '-') {
        return Err(ApiError::NotFound(format!("recording '{id}'")));
    }
    Ok(target.path_of(id))
}

/// The session's recordings (and those from before sessions).
pub async fn list_recordings(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Result<Json<Value>, ApiError> {
    let store = state.store.clone();
    let entries = blocking(move || store.recordings(&session.0).map_err(storage_error)).await?;
    let mut listed = Vec::new();
    for entry in entries {
        let size = recording_path(&state, &entry.id)
            .ok()
            .and_then(|p| std::fs::metadata(p).ok())
            .map(|m| m.len());
        listed.push(json!({ "recording": entry, "bytes": size }));
    }
    Ok(Json(json!({ "recordings": listed })))
}

/// `?key=` opens a recording without its session's cookie: the Rerun viewer, on another port,
/// fetches it with none.
#[derive(Debug, serde::Deserialize)]
pub struct RecordingKey {
    #[serde(default)]
    key: Option<String>,
}

/// The recording's file, to its session or to whoever has its key; to anyone else it does not
/// exist.
pub async fn download_recording(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(file): Path<String>,
    Query(RecordingKey { key }): Query<RecordingKey>,
) -> Result<Response, ApiError> {
    let id = file.strip_suffix(".rrd").unwrap_or(&file).to_string();
    let path = recording_path(&state, &id)?;
    let store = state.store.clone();
    let (asked, owner) = (id.clone(), session.0.clone());
    let may_open = blocking(move || {
        store
            .may_open_recording(&asked, &owner, key.as_deref())
            .map_err(storage_error)
    })
    .await?;
    if !may_open {
        return Err(ApiError::NotFound(format!("recording '{id}'")));
    }
    let bytes = tokio::fs::read(&path)
        .await
        .map_err(|_| ApiError::NotFound(format!("recording '{id}'")))?;
    let mut response = super::attachment("application/octet-stream", &format!("{id}.rrd"), bytes);
    // The web viewer, on its own port, fetches recordings from here.
    response.headers_mut().insert(
        axum::http::header::ACCESS_CONTROL_ALLOW_ORIGIN,
        axum::http::HeaderValue::from_static("*"),
    );
    Ok(response)
}

/// Deletes one of the session's recordings (the list entry and the file).
pub async fn delete_recording(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    let path = recording_path(&state, &id)?;
    if let Some(run) = state.runs.get_owned(&id, &session.0)
        && !run.is_closed()
    {
        let allowed = "a recording whose run is over";
        return Err(FieldError::new(
            "id",
            json!(id),
            allowed,
            "the run is still recording; stop it first",
        )
        .into());
    }
    let (store, removing) = (state.store.clone(), id.clone());
    let listed = blocking(move || {
        store
            .remove_recording(&removing, &session.0)
            .map_err(storage_error)
    })
    .await?;
    if !listed {
        return Err(ApiError::NotFound(format!("recording '{id}'")));
    }
    let _ = tokio::fs::remove_file(&path).await;
    Ok(StatusCode::NO_CONTENT)
}
