//! The zip bundle of runs.

use super::runs::find;
use super::{ApiError, body_error};
use crate::error::FieldError;
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::State;
use axum::extract::rejection::JsonRejection;
use axum::response::Response;
use axum::{Extension, Json};
use serde::Deserialize;
use serde_json::json;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BundleRequest {
    pub runs: Vec<String>,
    /// The page's charts as a PNG data URL (`data:image/png;base64,...`).
    #[serde(default)]
    pub charts_png: Option<String>,
}

pub async fn bundle(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    body: Result<Json<BundleRequest>, JsonRejection>,
) -> Result<Response, ApiError> {
    let Json(request) = body.map_err(body_error)?;
    if request.runs.is_empty() || request.runs.len() > 64 {
        return Err(FieldError::new(
            "runs",
            json!(request.runs.len()),
            "1 to 64 run ids",
            "no runs to bundle",
        )
        .into());
    }
    let runs = request
        .runs
        .iter()
        .map(|id| find(&state.runs, id, &session))
        .collect::<Result<Vec<_>, _>>()?;
    let png = match &request.charts_png {
        Some(url) => {
            use base64::Engine;
            let data = url.strip_prefix("data:image/png;base64,").unwrap_or(url);
            Some(
                base64::engine::general_purpose::STANDARD
                    .decode(data)
                    .map_err(|e| {
                        FieldError::new(
                            "charts_png",
                            json!("(image data)"),
                            "a PNG data URL",
                            format!("not base64: {e}"),
                        )
                    })?,
            )
        }
        None => None,
    };
    let zipped = runs.clone();
    let zip = super::blocking(move || {
        crate::runs::export::bundle(&zipped, png.as_deref())
            .map_err(|e| ApiError::Internal(format!("the bundle failed: {e}")))
    })
    .await?;
    let name = if runs.len() == 1 {
        runs[0].id.clone()
    } else {
        "comparison".into()
    };
    Ok(super::attachment(
        "application/zip",
        &format!("policylab-{name}.zip"),
        zip,
    ))
}
