//! The JSON API: runs (create, list, get, control, delete), parameter schemas, the GAE
//! calculator. Bad input gets a 4xx whose body names the field, the value and what is allowed.

use crate::lab::{FieldError, RunRequest};
use crate::runs::{Control, RunManager};
use crate::web::AppState;
use axum::Json;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use labs::pg::schema::Algorithm;
use serde::Deserialize;
use serde_json::{Value, json};

pub enum ApiError {
    BadRequest(FieldError),
    NotFound(String),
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
fn body_error(rejection: JsonRejection) -> ApiError {
    ApiError::BadRequest(FieldError::new(
        "body",
        Value::Null,
        "the documented JSON object",
        rejection.body_text(),
    ))
}

pub async fn create_run(
    State(state): State<AppState>,
    body: Result<Json<RunRequest>, JsonRejection>,
) -> Result<Response, ApiError> {
    let Json(request) = body.map_err(body_error)?;
    let store = state.store.clone();
    let config = request.validate(&|name| store.map(name).ok().flatten())?;
    let run = state.runs.create(config);
    if state.runs.recording().is_some() {
        let config = serde_json::to_string(
            &json!({ "request": run.config.request, "params": run.summary().params }),
        )
        .expect("JSON");
        let lab = format!("{} {}", run.config.request.env, run.config.algorithm.name());
        state
            .store
            .add_recording(&run.id, &crate::runs::recording_name(&run), &lab, &config)
            .map_err(storage_error)?;
    }
    Ok((StatusCode::CREATED, Json(run.summary())).into_response())
}

pub async fn list_runs(State(state): State<AppState>) -> Json<Value> {
    let runs: Vec<Value> = state
        .runs
        .list()
        .iter()
        .map(|r| json!(r.summary()))
        .collect();
    Json(json!({ "runs": runs }))
}

fn find(runs: &RunManager, id: &str) -> Result<std::sync::Arc<crate::runs::Run>, ApiError> {
    runs.get(id)
        .ok_or_else(|| ApiError::NotFound(format!("run '{id}'")))
}

pub async fn get_run(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<Value>, ApiError> {
    Ok(Json(json!(find(&state.runs, &id)?.summary())))
}

pub async fn delete_run(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<StatusCode, ApiError> {
    state
        .runs
        .delete(&id)
        .map(|_| StatusCode::NO_CONTENT)
        .ok_or_else(|| ApiError::NotFound(format!("run '{id}'")))
}

/// A control as JSON: `{"action": "pause" | "resume" | "step" | "stop"}`,
/// `{"action": "set", "name": ..., "value": ...}`, `{"action": "train_delay_ms", "value": ...}`,
/// `{"action": "animation_speed", "value": ...}`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlRequest {
    pub action: String,
    #[serde(default)]
    pub name: Option<String>,
    #[serde(default)]
    pub value: Option<f64>,
}

pub const ACTIONS: &str = "pause, resume, step, stop, set, train_delay_ms, animation_speed";

impl ControlRequest {
    pub fn to_control(&self) -> Result<Control, FieldError> {
        let value = || {
            self.value.filter(|v| v.is_finite()).ok_or_else(|| {
                FieldError::new(
                    "value",
                    json!(self.value),
                    "a finite number",
                    format!("'{}' needs a value", self.action),
                )
            })
        };
        Ok(match self.action.as_str() {
            "pause" => Control::Pause,
            "resume" => Control::Resume,
            "step" => Control::Step,
            "stop" => Control::Stop,
            "set" => {
                let name = self.name.clone().ok_or_else(|| {
                    FieldError::new(
                        "name",
                        Value::Null,
                        "a parameter name",
                        "'set' needs a name",
                    )
                })?;
                Control::Set {
                    name,
                    value: value()?,
                }
            }
            "train_delay_ms" => {
                let ms = value()?;
                if !(0.0..=10_000.0).contains(&ms) {
                    return Err(FieldError::new(
                        "value",
                        json!(ms),
                        "0 to 10000",
                        "training delay out of range",
                    ));
                }
                Control::TrainDelay(ms as u64)
            }
            "animation_speed" => Control::AnimationSpeed(value()?),
            other => {
                return Err(FieldError::new(
                    "action",
                    json!(other),
                    ACTIONS,
                    format!("unknown action '{other}'"),
                ));
            }
        })
    }
}

pub async fn control_run(
    State(state): State<AppState>,
    Path(id): Path<String>,
    body: Result<Json<ControlRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let run = find(&state.runs, &id)?;
    let Json(request) = body.map_err(body_error)?;
    run.control(request.to_control()?)?;
    Ok(Json(json!({ "ok": true, "action": request.action })))
}

pub async fn schema(Path(algo): Path<String>) -> Result<Json<Value>, ApiError> {
    let algorithm: Algorithm = algo.parse().map_err(|e: String| {
        FieldError::new(
            "algo",
            json!(algo),
            Algorithm::ALL.map(|a| a.name()).join(", "),
            e,
        )
    })?;
    Ok(Json(
        json!({ "algo": algorithm.name(), "params": algorithm.schema() }),
    ))
}

pub async fn gae(body: String) -> Result<Json<Value>, ApiError> {
    let result = crate::gae::calculate(&body)
        .map_err(|e| FieldError::new("body", Value::Null, "a rollout as in `policylab gae`", e))?;
    Ok(Json(
        serde_json::from_str(&result).expect("the calculator prints JSON"),
    ))
}

fn check_name(field: &str, name: &str) -> Result<(), FieldError> {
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

fn storage_error(error: String) -> ApiError {
    ApiError::Internal(error)
}

/// The shipped maps, then the saved ones: name, rows and whether it shipped.
pub fn all_maps(store: &crate::store::Store) -> Result<Vec<Value>, String> {
    let mut maps: Vec<Value> = labs::env::maps::NAMES
        .iter()
        .map(|&name| json!({ "name": name, "rows": labs::env::maps::named(name).expect("shipped").rows(), "builtin": true }))
        .collect();
    for (name, text) in store.maps()? {
        let rows = labs::env::gridworld::GridMap::parse(&text)
            .map(|m| m.rows())
            .unwrap_or_default();
        maps.push(json!({ "name": name, "rows": rows, "text": text, "builtin": false }));
    }
    Ok(maps)
}

pub async fn list_maps(State(state): State<AppState>) -> Result<Json<Value>, ApiError> {
    Ok(Json(
        json!({ "maps": all_maps(&state.store).map_err(storage_error)? }),
    ))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SaveMap {
    pub text: String,
}

pub async fn save_map(
    State(state): State<AppState>,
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
    let map = labs::env::gridworld::GridMap::parse(&text).map_err(|e| {
        FieldError::new(
            "text",
            json!(text),
            "a map of . # S G X with a start",
            e.to_string(),
        )
    })?;
    state
        .store
        .save_map(&name, &map.to_text())
        .map_err(storage_error)?;
    Ok(Json(json!({ "saved": name })))
}

fn check_lab(lab: &str) -> Result<(), FieldError> {
    if crate::presets::LABS_WITH_PRESETS.contains(&lab) {
        Ok(())
    } else {
        Err(FieldError::new(
            "lab",
            json!(lab),
            crate::presets::LABS_WITH_PRESETS.join(", "),
            format!("unknown lab '{lab}'"),
        ))
    }
}

pub async fn list_presets(
    State(state): State<AppState>,
    Path(lab): Path<String>,
) -> Result<Json<Value>, ApiError> {
    check_lab(&lab)?;
    let mut presets = crate::presets::builtin(&lab);
    presets.extend(state.store.presets(&lab).map_err(storage_error)?);
    Ok(Json(json!({ "presets": presets })))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavePreset {
    pub name: String,
    pub query: String,
}

pub async fn save_preset(
    State(state): State<AppState>,
    Path(lab): Path<String>,
    body: Result<Json<SavePreset>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    check_lab(&lab)?;
    let Json(preset) = body.map_err(body_error)?;
    check_name("name", &preset.name)?;
    if preset.query.len() > 4000 {
        return Err(FieldError::new(
            "query",
            json!(preset.query.len()),
            "at most 4000 characters",
            "the configuration is too long",
        )
        .into());
    }
    state
        .store
        .save_preset(&lab, &preset.name, preset.query.trim_start_matches('?'))
        .map_err(storage_error)?;
    Ok(Json(json!({ "saved": preset.name })))
}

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
        .map(|id| find(&state.runs, id))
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
    let zip = crate::bundle::bundle(&runs, png.as_deref())
        .map_err(|e| ApiError::Internal(format!("the bundle failed: {e}")))?;
    let name = if runs.len() == 1 {
        runs[0].id.clone()
    } else {
        "comparison".into()
    };
    let headers = [
        (
            axum::http::header::CONTENT_TYPE,
            "application/zip".to_string(),
        ),
        (
            axum::http::header::CONTENT_DISPOSITION,
            format!("attachment; filename=\"policylab-{name}.zip\""),
        ),
    ];
    Ok((headers, zip).into_response())
}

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
