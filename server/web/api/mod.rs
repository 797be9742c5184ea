//! The JSON API, one file per resource. Bad input gets a 4xx whose body names the field, the
//! value and what is allowed.

use crate::error::FieldError;
use crate::store::StoreError;
use axum::Json;
use axum::extract::rejection::JsonRejection;
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde_json::{Value, json};

pub mod bundle;
pub mod compute;
pub mod dagger;
pub mod demonstrations;
pub mod exact;
pub mod homework;
pub mod maps;
pub mod presets;
pub mod recordings;
pub mod runs;
pub mod session;

/// A file the browser saves as `filename` instead of showing it.
pub(crate) fn attachment(
    content_type: &'static str,
    filename: &str,
    body: impl IntoResponse,
) -> Response {
    let headers = [
        (header::CONTENT_TYPE, content_type.to_string()),
        (
            header::CONTENT_DISPOSITION,
            format!("attachment; filename=\"{filename}\""),
        ),
    ];
    (headers, body).into_response()
}

pub enum ApiError {
    BadRequest(FieldError),
    NotFound(String),
    /// The request is fine but the state of the thing it names does not allow it.
    Conflict(String),
    /// The requester has reached a limit of the server's; it says which.
    TooMany(String),
    /// The request's body is over the server's size limit.
    TooLarge(String),
    /// The server failed (the database, an archive): the user is told what did not happen.
    Internal(String),
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let (status, body) = match self {
            ApiError::BadRequest(error) => (StatusCode::BAD_REQUEST, json!(error)),
            ApiError::NotFound(what) => (
                StatusCode::NOT_FOUND,
                json!({ "error": format!("no {what}") }),
            ),
            ApiError::Conflict(why) => (StatusCode::CONFLICT, json!({ "error": why })),
            ApiError::TooMany(why) => (StatusCode::TOO_MANY_REQUESTS, json!({ "error": why })),
            ApiError::TooLarge(why) => (StatusCode::PAYLOAD_TOO_LARGE, json!({ "error": why })),
            ApiError::Internal(error) => {
                (StatusCode::INTERNAL_SERVER_ERROR, json!({ "error": error }))
            }
        };
        (status, Json(body)).into_response()
    }
}

impl From<FieldError> for ApiError {
    fn from(error: FieldError) -> Self {
        ApiError::BadRequest(error)
    }
}

/// Refuses a request whose body is announced over `limit` bytes, before reading it: 413 with
/// the limit's name. (A body of unannounced length meets the same limit as it is read, through
/// `DefaultBodyLimit`.)
pub async fn refuse_large_bodies(
    axum::extract::State(limit): axum::extract::State<usize>,
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let announced = request
        .headers()
        .get(axum::http::header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok()?.parse::<usize>().ok());
    if announced.is_some_and(|length| length > limit) {
        return too_large(limit).into_response();
    }
    next.run(request).await
}

fn too_large(limit: usize) -> ApiError {
    ApiError::TooLarge(format!(
        "the request is over the server's limit of {} KiB (--max-request-kb)",
        limit / 1024
    ))
}

/// A body that is not the expected JSON, named as an error of the whole body.
pub(crate) fn body_error(rejection: JsonRejection) -> ApiError {
    if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
        return ApiError::TooLarge(format!(
            "the request is over the server's size limit (--max-request-kb): {}",
            rejection.body_text()
        ));
    }
    ApiError::BadRequest(FieldError::new(
        "body",
        Value::Null,
        "the documented JSON object",
        rejection.body_text(),
    ))
}

pub(crate) fn check_name(field: &str, name: &str) -> Result<(), FieldError> {
    let fine = !name.is_empty()
        && name.len() <= 60
        && name
            .chars()
            .all(|c| c.is_alphanumeric() || " _-.".contains(c));
    if fine {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            json!(name),
            "1 to 60 letters, digits, spaces, _ - .",
            "not a usable name",
        ))
    }
}

/// Every error of the API is JSON that says what was wrong: the few that axum writes itself as
/// text (a path segment of the wrong type, a route that does not exist, a method it does not
/// take) are rewritten so, a 400 naming the path as its field.
pub async fn json_errors(
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    if !request.uri().path().starts_with("/api/") {
        return next.run(request).await;
    }
    let path = request.uri().path().to_string();
    let response = next.run(request).await;
    let status = response.status();
    let is_json = response
        .headers()
        .get(axum::http::header::CONTENT_TYPE)
        .is_some_and(|t| t.as_bytes().starts_with(b"application/json"));
    if !(status.is_client_error() || status.is_server_error()) || is_json {
        return response;
    }
    let text = axum::body::to_bytes(response.into_body(), 64 * 1024)
        .await
        .map(|bytes| String::from_utf8_lossy(&bytes).into_owned())
        .unwrap_or_default();
    let error = if text.is_empty() {
        format!("{path}: {}", status.canonical_reason().unwrap_or("refused"))
    } else {
        text
    };
    let mut body = json!({ "error": error });
    if status == StatusCode::BAD_REQUEST {
        body["field"] = json!("path");
        body["value"] = json!(path);
    }
    (status, Json(body)).into_response()
}

/// Work on a blocking thread: SQLite's synced writes, map parsing, building a run's job and
/// zipping a bundle stay off the async runtime's threads.
pub(crate) async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(work)
        .await
        .map_err(|e| ApiError::Internal(format!("the server's work on the request stopped: {e}")))?
}

pub(crate) fn storage_error(error: StoreError) -> ApiError {
    ApiError::Internal(error.to_string())
}

impl From<StoreError> for ApiError {
    fn from(error: StoreError) -> Self {
        storage_error(error)
    }
}
