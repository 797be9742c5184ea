//! Recordings: list, download, delete.

use super::{ApiError, storage_error};
use crate::runs::catalogue::FieldError;
use crate::web::AppState;
use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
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

pub async fn list_recordings(State(state): State<AppState>) -> Result<Json<Value>, ApiError> {
    let entries = state.store.recordings().map_err(storage_error)?;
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

pub async fn download_recording(
    State(state): State<AppState>,
    Path(file): Path<String>,
) -> Result<Response, ApiError> {
    let id = file.strip_suffix(".rrd").unwrap_or(&file).to_string();
    let path = recording_path(&state, &id)?;
    let bytes = tokio::fs::read(&path)
        .await
        .map_err(|_| ApiError::NotFound(format!("recording '{id}'")))?;
    let headers = [
        (
            axum::http::header::CONTENT_TYPE,
            "application/octet-stream".to_string(),
        ),
        (
            axum::http::header::CONTENT_DISPOSITION,
            format!("attachment; filename=\"{id}.rrd\""),
        ),
        // The web viewer, on its own port, fetches recordings from here.
        (
            axum::http::header::ACCESS_CONTROL_ALLOW_ORIGIN,
            "*".to_string(),
        ),
    ];
    Ok((headers, bytes).into_response())
}

pub async fn delete_recording(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    let path = recording_path(&state, &id)?;
    if let Some(run) = state.runs.get(&id)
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
    let listed = state.store.remove_recording(&id).map_err(storage_error)?;
    let removed = tokio::fs::remove_file(&path).await.is_ok();
    if listed || removed {
        Ok(StatusCode::NO_CONTENT)
    } else {
        Err(ApiError::NotFound(format!("recording '{id}'")))
    }
}
