//! Instructor mode. At start the server prints a link with a random token; whoever opens it
//! gets the instructor's cookie, and with it (or the token in an `x-instructor-token` header)
//! sees every session's runs, ends any of them, and shows one to the class, which every
//! student page offers to follow live. Without the token none of this exists: its pages and
//! endpoints answer 404.

use super::AppState;
use super::api::{ApiError, body_error};
use crate::error::FieldError;
use crate::runs::{Run, RunManager};
use axum::Json;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, Query, State};
use axum::http::{HeaderMap, header};
use axum::response::{IntoResponse, Response};
use serde_json::{Value, json};
use std::sync::{Arc, RwLock};

pub const COOKIE: &str = "policylab_instructor";

/// The instructor's token, and the run the instructor is showing the class.
pub struct Classroom {
    token: Option<String>,
    shown: RwLock<Option<Shown>>,
}

/// A run shown to the class, with the name its student went by when it was shown: every
/// student's page asks every few seconds, and the answer needs no database.
#[derive(Clone)]
struct Shown {
    id: String,
    student: Option<String>,
}

impl Classroom {
    pub fn with_instructor(token: String) -> Self {
        Classroom {
            token: Some(token),
            shown: RwLock::new(None),
        }
    }

    /// No instructor link (the benches' servers).
    pub fn without_instructor() -> Self {
        Classroom {
            token: None,
            shown: RwLock::new(None),
        }
    }

    pub fn token(&self) -> Option<&str> {
        self.token.as_deref()
    }

    /// The run shown to the class, while the server still holds it.
    pub fn shown(&self, runs: &RunManager) -> Option<Arc<Run>> {
        let id = self.shown.read().unwrap().as_ref()?.id.clone();
        runs.get(&id)
    }
}

/// Shows `run` to the class (None: nothing), under the name its student goes by now.
async fn show(state: &AppState, run: Option<Arc<Run>>) -> Result<(), ApiError> {
    let shown = match run {
        Some(run) => {
            let (store, owner) = (state.store.clone(), run.owner.clone());
            let student =
                super::api::blocking(move || Ok(store.display_name(&owner).ok().flatten())).await?;
            Some(Shown {
                id: run.id.clone(),
                student,
            })
        }
        None => None,
    };
    *state.classroom.shown.write().unwrap() = shown;
    Ok(())
}

/// Whether the request carries the instructor's token.
fn is_instructor(state: &AppState, headers: &HeaderMap) -> bool {
    let Some(token) = state.classroom.token() else {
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

/// The instructor's answer, or 404 for everybody else.
pub(super) fn instructor_only(state: &AppState, headers: &HeaderMap) -> Result<(), ApiError> {
    if is_instructor(state, headers) {
        Ok(())
    } else {
        Err(not_found())
    }
}

#[derive(Debug, serde::Deserialize)]
pub struct Link {
    token: Option<String>,
}

#[derive(askama::Template)]
#[template(path = "instructor.html")]
struct InstructorPage;

/// `GET /instructor?token=...` (the printed link: it also sets the instructor's cookie, for the
/// rest of the visit) or `GET /instructor` with that cookie: the instructor's page.
pub async fn enter(
    State(state): State<AppState>,
    headers: HeaderMap,
    Query(link): Query<Link>,
) -> Response {
    let Some(token) = state.classroom.token() else {
        return not_found().into_response();
    };
    match link.token {
        Some(given) if given == token => {
            let cookie = cookie::Cookie::build((COOKIE, given))
                .http_only(true)
                .same_site(cookie::SameSite::Strict)
                .path("/")
                .build();
            let page = super::pages::render(InstructorPage);
            ([(header::SET_COOKIE, cookie.to_string())], page).into_response()
        }
        None if is_instructor(&state, &headers) => super::pages::render(InstructorPage),
        _ => not_found().into_response(),
    }
}

/// `GET /api/instructor/runs`: every session's runs, oldest first, with the name each session
/// goes by, the run's parameters and its last mean return.
pub async fn class_runs(
    State(state): State<AppState>,
    headers: HeaderMap,
) -> Result<Json<Value>, ApiError> {
    instructor_only(&state, &headers)?;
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
    instructor_only(&state, &headers)?;
    let run = state
        .runs
        .get(&id)
        .ok_or_else(|| ApiError::NotFound(format!("run '{id}'")))?;
    run.control(crate::runs::Control::Stop)?;
    Ok(Json(json!({ "stopped": id })))
}

#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShowRequest {
    /// The run to show the class; null shows nothing.
    run: Option<String>,
}

/// `POST /api/instructor/show`: shows one run (anybody's) to the class, or nothing.
pub async fn show_run(
    State(state): State<AppState>,
    headers: HeaderMap,
    body: Result<Json<ShowRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    instructor_only(&state, &headers)?;
    let Json(request) = body.map_err(body_error)?;
    let run = match &request.run {
        Some(id) => Some(state.runs.get(id).ok_or_else(|| {
            let allowed = "the id of a run the server holds, or null";
            FieldError::new("run", json!(id), allowed, "no such run")
        })?),
        None => None,
    };
    show(&state, run).await?;
    Ok(Json(json!({ "shown": request.run })))
}

/// `GET /api/shown`, to anybody: the run the instructor is showing the class (null when none),
/// what it trains and whose it is.
pub async fn shown(State(state): State<AppState>) -> Json<Value> {
    let shown = state.classroom.shown.read().unwrap().clone();
    let Some((Shown { id, student }, run)) =
        shown.and_then(|shown| state.runs.get(&shown.id).map(|run| (shown, run)))
    else {
        return Json(json!({ "run": null }));
    };
    let config = &run.config.request;
    Json(json!({ "run": {
        "id": id, "algo": config.algo, "env": config.env, "student": student,
    }}))
}

/// `GET /api/instructor/demonstrations`: every demonstration a student shared with the class,
/// with the name the student goes by.
pub async fn shared_demonstrations(
    State(state): State<AppState>,
    headers: HeaderMap,
) -> Result<Json<Value>, ApiError> {
    instructor_only(&state, &headers)?;
    let store = state.store.clone();
    let rows = super::api::blocking(move || {
        let shared = store
            .shared_demonstrations()
            .map_err(super::api::storage_error)?;
        Ok(shared
            .into_iter()
            .map(|(demonstration, owner)| {
                let mut row = json!(demonstration);
                row["student"] = json!(store.display_name(&owner).ok().flatten());
                row
            })
            .collect::<Vec<Value>>())
    })
    .await?;
    Ok(Json(json!({ "demonstrations": rows })))
}

#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClassRunRequest {
    /// bc or irl.
    algo: String,
    /// Ids of demonstrations the class shared, all of one environment and map.
    demonstrations: Vec<i64>,
}

/// `POST /api/instructor/class-run`: the class as the expert. One behavioral-cloning or
/// MaxEnt IRL run on the demonstrations students shared, the instructor's own, shown to the
/// class at once.
pub async fn class_run(
    State(state): State<AppState>,
    headers: HeaderMap,
    axum::Extension(session): axum::Extension<super::session::Session>,
    body: Result<Json<ClassRunRequest>, JsonRejection>,
) -> Result<(axum::http::StatusCode, Json<Value>), ApiError> {
    instructor_only(&state, &headers)?;
    let Json(request) = body.map_err(body_error)?;
    if !["bc", "irl"].contains(&request.algo.as_str()) {
        let allowed = "bc or irl";
        let why = "the class's demonstrations train a clone or recover a reward";
        return Err(FieldError::new("algo", json!(request.algo), allowed, why).into());
    }
    if let Some(why) = state.runs.refuse_another(&session.0) {
        return Err(ApiError::TooMany(why));
    }
    let demonstrations =
        super::api::demonstrations::shared_for_a_run(&state, &request.demonstrations).await?;
    let run_request: crate::runs::catalogue::RunRequest = serde_json::from_value(json!({
        "env": demonstrations.env,
        "map_text": demonstrations.map_text,
        "algo": request.algo,
        "demonstrations": request.demonstrations,
    }))
    .map_err(|e| ApiError::Internal(format!("the class's run request: {e}")))?;
    let (runs, owner) = (state.runs.clone(), session.0.clone());
    let run = super::api::blocking(move || {
        // The map is the demonstrations' own text; no saved map is looked up.
        let mut config = run_request.validate(&|_: &str| Err("a saved map".to_string()))?;
        config.learn_from(demonstrations)?;
        runs.create(config, &owner).map_err(|e| {
            FieldError::new(
                "demonstrations",
                Value::Null,
                "demonstrations a run can learn from",
                e.0,
            )
            .into()
        })
    })
    .await?;
    show(&state, Some(run.clone())).await?;
    Ok((
        axum::http::StatusCode::CREATED,
        Json(json!({ "id": run.id, "shown": true })),
    ))
}

/// `GET /api/instructor/sessions`: who has what. Every session that keeps anything (or has a
/// name), by the name it goes by: its runs in memory, recordings and their bytes,
/// demonstrations (and how many it shared), maps and presets. Sessions' ids stay private.
pub async fn holdings(
    State(state): State<AppState>,
    headers: HeaderMap,
) -> Result<Json<Value>, ApiError> {
    instructor_only(&state, &headers)?;
    let store = state.store.clone();
    let runs = state.runs.list();
    let target = state.runs.recording().cloned();
    let rows = super::api::blocking(move || {
        let mut holdings = store.holdings().map_err(super::api::storage_error)?;
        for run in &runs {
            holdings.entry(run.owner.clone()).or_default();
        }
        let mut rows: Vec<Value> = holdings
            .into_iter()
            .map(|(owner, held)| {
                let bytes: u64 = held
                    .recording_ids
                    .iter()
                    .filter_map(|id| target.as_ref().map(|t| t.path_of(id)))
                    .filter_map(|path| std::fs::metadata(path).ok())
                    .map(|m| m.len())
                    .sum();
                let mut row = json!(held);
                row["runs_in_memory"] = json!(runs.iter().filter(|r| r.owner == owner).count());
                row["recording_bytes"] = json!(bytes);
                row
            })
            .collect();
        rows.sort_by_key(|row| row["display_name"].as_str().map(str::to_lowercase));
        Ok(rows)
    })
    .await?;
    Ok(Json(json!({ "sessions": rows })))
}
