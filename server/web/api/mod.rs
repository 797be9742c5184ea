//! The JSON API, one file per resource. Bad input gets a 4xx whose body names the field, the
//! value and what is allowed.

use crate::runs::catalogue::FieldError;
use axum::Json;
use axum::extract::rejection::JsonRejection;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde_json::{Value, json};

pub mod bundle;
pub mod compute;
pub mod dagger;
pub mod demonstrations;
pub mod imitation;
pub mod irl;
pub mod maps;
pub mod presets;
pub mod recordings;
pub mod runs;
pub mod theory;

pub enum ApiError {
    BadRequest(FieldError),
    NotFound(String),
    /// The request is fine but the state of the thing it names does not allow it.
    Conflict(String),
    /// The requester has reached a limit of the server's; it says which.
    TooMany(String),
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

/// A body that is not the expected JSON, named as an error of the whole body.
pub(crate) fn body_error(rejection: JsonRejection) -> ApiError {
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

pub(crate) fn storage_error(error: String) -> ApiError {
    ApiError::Internal(error)
}
