//! Instructor mode. At start the server prints a link with a random token; whoever opens it
//! gets the instructor's cookie, and with it (or the token in an `x-instructor-token` header)
//! sees every session's runs and may end any of them. Without the token none of this exists:
//! its pages and endpoints answer 404.

use super::AppState;
use super::api::ApiError;
use axum::Json;
use axum::extract::{Path, Query, State};
use axum::http::{HeaderMap, header};
use axum::response::{IntoResponse, Response};
use serde_json::{Value, json};

pub const COOKIE: &str = "policylab_instructor";

/// Whether the request carries the instructor's token.
fn is_instructor(state: &AppState, headers: &HeaderMap) -> bool {
    let Some(token) = state.instructor.as_deref() else {
        return false;
    };
    let in_header = headers
        .get("x-instructor-token")
        .and_then(|v| v.to_str().ok())
        .is_some_and(|given| given == token);
    let in_cookie = headers
        .get_all(header::COOKIE)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(cookie::Cookie::split_parse)
        .filter_map(Result::ok)
        .any(|c| c.name() == COOKIE && c.value() == token);
    in_header || in_cookie
}

fn not_found() -> ApiError {
    ApiError::NotFound("such page".into())
}

#[derive(Debug, serde::Deserialize)]
pub struct Link {
    token: String,
}

/// `GET /instructor?token=...`: the instructor's cookie, for the rest of the visit.
pub async fn enter(State(state): State<AppState>, Query(link): Query<Link>) -> Response {
    if state.instructor.as_deref() != Some(link.token.as_str()) {
        return not_found().into_response();
    }
    let cookie = cookie::Cookie::build((COOKIE, link.token))
        .http_only(true)
        .same_site(cookie::SameSite::Strict)
        .path("/")
        .build();
    (
        [(header::SET_COOKIE, cookie.to_string())],
        Json(json!({ "instructor": true, "runs": "/api/instructor/runs" })),
    )
        .into_response()
}

/// `GET /api/instructor/runs`: every session's runs, oldest first, with the name each session
/// goes by, the run's parameters and its last mean return.
pub async fn class_runs(
    State(state): State<AppState>,
    headers: HeaderMap,
) -> Result<Json<Value>, ApiError> {
    if !is_instructor(&state, &headers) {
        return Err(not_found());
    }
    let mut runs = state.runs.list();
    runs.sort_by_key(|run| run.created);
    let store = state.store.clone();
    let rows = super::api::blocking(move || {
        Ok(runs
            .iter()
            .map(|run| {
                let summary = run.summary();
                let last = summary.last.unwrap_or_default();
                json!({
                    "id": run.id,
                    "student": store.display_name(&run.owner).ok().flatten(),
                    "algo": summary.config.algo,
                    "env": summary.config.env,
                    "params": summary.params,
                    "state": summary.state,
                    "updates": summary.updates,
                    "mean_return": last["scalars"]["return"],
                })
            })
            .collect::<Vec<Value>>())
    })
    .await?;
    Ok(Json(json!({ "runs": rows })))
}

/// `POST /api/instructor/runs/{id}/stop`: ends anybody's run.
pub async fn stop_run(
    State(state): State<AppState>,
    headers: HeaderMap,
    Path(id): Path<String>,
) -> Result<Json<Value>, ApiError> {
    if !is_instructor(&state, &headers) {
        return Err(not_found());
    }
    let run = state
        .runs
        .get(&id)
        .ok_or_else(|| ApiError::NotFound(format!("run '{id}'")))?;
    run.control(crate::runs::Control::Stop)?;
    Ok(Json(json!({ "stopped": id })))
}
