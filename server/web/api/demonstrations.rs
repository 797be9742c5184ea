//! Demonstrations: saved the moment a page sends them (committed with full sync before the
//! answer says so), listed, renamed, deleted, and exported and imported as one documented JSON
//! file: `env`, the gridworld's `map` (a name) or `map_text`, and `trajectories` in the
//! `imitation` library's shape (`obs`, `acts`, `rews`, `terminal`, with an optional `name` and
//! `recorded_by`). A file is validated whole before anything is saved, and saved in one
//! transaction: a rejected import touches nothing.

use super::{ApiError, body_error, check_name, storage_error};
use crate::error::FieldError;
use crate::imitation_npz;
use crate::runs::catalogue::{Demonstrations, find_map, parse_map};
use crate::runs::registry::Environment;
use crate::store::StoreError;
use crate::store::{Demonstration, NewDemonstration, Store};
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, Query, State};
use axum::response::{IntoResponse, Response};
use axum::{Extension, Json};
use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, GridMap, Gridworld};
use labs::imitation::trajectory::{Trajectory, validate};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use std::sync::Arc;

#[derive(Debug, Serialize, Deserialize)]
pub struct NamedTrajectory {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub recorded_by: Option<String>,
    #[serde(flatten)]
    pub trajectory: Trajectory,
}

/// The file format of an export and an import, and the body of a save.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DemonstrationFile {
    pub env: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map_text: Option<String>,
    pub trajectories: Vec<NamedTrajectory>,
}

/// A store call on a blocking thread.
async fn with_store<T: Send + 'static>(
    store: &Arc<Store>,
    work: impl FnOnce(&Store) -> Result<T, StoreError> + Send + 'static,
) -> Result<T, ApiError> {
    let store = Arc::clone(store);
    super::blocking(move || work(&store).map_err(storage_error)).await
}

/// The gridworld the file's map names or spells out.
fn map_of(
    state: &AppState,
    session: &Session,
    file: &DemonstrationFile,
) -> Result<GridMap, FieldError> {
    if let Some(text) = &file.map_text {
        return parse_map("map_text", text);
    }
    let name = file.map.as_deref().ok_or_else(|| {
        FieldError::new(
            "map",
            Value::Null,
            "a map's name, or map_text",
            "a gridworld demonstration needs its map",
        )
    })?;
    find_map(name, &|name: &str| {
        super::maps::saved_map(&state.store, session, name)
    })
}

/// Checks every trajectory of the file against its environment; the first bad one named with
/// its index and field.
fn check_all<E: labs::imitation::trajectory::Demonstrated>(
    file: &DemonstrationFile,
    env: &E,
) -> Result<(), FieldError> {
    if file.trajectories.is_empty() {
        return Err(FieldError::new(
            "trajectories",
            json!([]),
            "one or more trajectories",
            "there is nothing to save",
        ));
    }
    for (i, named) in file.trajectories.iter().enumerate() {
        validate(&named.trajectory, env).map_err(|e| {
            FieldError::new(
                format!("trajectories[{i}].{}", e.field),
                Value::Null,
                "a trajectory this environment could have produced",
                e.reason,
            )
        })?;
        for (field, name) in [("name", &named.name), ("recorded_by", &named.recorded_by)] {
            if let Some(name) = name {
                check_name(&format!("trajectories[{i}].{field}"), name)?;
            }
        }
    }
    Ok(())
}

/// What the store will hold for each trajectory, once all of them are checked.
struct Checked {
    env: &'static str,
    map_name: Option<String>,
    map_text: Option<String>,
}

/// The shipped or saved map that is `map`, for a file that gave only its text: so that a page
/// listing the demonstrations of a map finds imported ones too.
fn name_of(state: &AppState, session: &Session, map: &GridMap) -> Option<String> {
    let saved = state.store.maps(&session.0).unwrap_or_default();
    let shipped = labs::env::maps::NAMES
        .iter()
        .map(|&name| (name.to_string(), labs::env::maps::named(name)));
    let saved = saved
        .into_iter()
        .map(|(name, text)| (name, GridMap::parse(&text).ok()));
    shipped
        .chain(saved)
        .find(|(_, candidate)| candidate.as_ref() == Some(map))
        .map(|(name, _)| name)
}

fn check(
    state: &AppState,
    session: &Session,
    file: &DemonstrationFile,
) -> Result<Checked, FieldError> {
    match file.env.as_str() {
        "cartpole" => {
            check_all(file, &CartPole::default())?;
            Ok(Checked {
                env: "cartpole",
                map_name: None,
                map_text: None,
            })
        }
        "gridworld" => {
            let map = map_of(state, session, file)?;
            let text = map.to_text();
            check_all(file, &Gridworld::new(map.clone(), Features::OneHot))?;
            let map_name = match &file.map {
                Some(name) => Some(name.clone()),
                None => name_of(state, session, &map),
            };
            Ok(Checked {
                env: "gridworld",
                map_name,
                map_text: Some(text),
            })
        }
        other => Err(FieldError::new(
            "env",
            json!(other),
            "cartpole or gridworld",
            "unknown environment",
        )),
    }
}

/// POST /api/demonstrations: one trajectory from the recording page, or a whole file.
pub async fn save(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    body: Result<Json<DemonstrationFile>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(file) = body.map_err(body_error)?;
    save_file(state, session, file).await
}

/// Where an npz's demonstrations were recorded, which the file does not say.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NpzImport {
    env: String,
    #[serde(default)]
    map: Option<String>,
}

/// The observations an npz of `env` holds.
fn observations_of(env: &str) -> Result<imitation_npz::Observations, FieldError> {
    Environment::parse(env).map(imitation_npz::Observations::of)
}

/// POST /api/demonstrations/npz?env=gridworld&map=NAME: an npz in the imitation library's
/// layout (the body), recorded on `env` and `map`, checked and saved as a JSON import is.
pub async fn import_npz(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Query(query): Query<NpzImport>,
    body: axum::body::Bytes,
) -> Result<Json<Value>, ApiError> {
    let trajectories = imitation_npz::read(&body, observations_of(&query.env)?).map_err(|e| {
        FieldError::new(
            format!("file.{}", e.array),
            Value::Null,
            "an npz as imitation.data.serialize.load reads it",
            e.reason,
        )
    })?;
    let file = DemonstrationFile {
        env: query.env,
        map: query.map,
        map_text: None,
        trajectories: trajectories
            .into_iter()
            .map(|trajectory| NamedTrajectory {
                name: None,
                recorded_by: None,
                trajectory,
            })
            .collect(),
    };
    save_file(state, session, file).await
}

async fn save_file(
    state: AppState,
    session: Session,
    file: DemonstrationFile,
) -> Result<Json<Value>, ApiError> {
    let checked = check(&state, &session, &file)?;
    let ids = with_store(&state.store, move |store| {
        let rows: Vec<(String, String, String)> = file
            .trajectories
            .iter()
            .map(|t| {
                let trajectory =
                    serde_json::to_string(&t.trajectory).expect("trajectories serialise");
                let name = t
                    .name
                    .clone()
                    .unwrap_or_else(|| format!("{} demonstration", checked.env));
                (
                    name,
                    t.recorded_by.clone().unwrap_or_else(|| "anonymous".into()),
                    trajectory,
                )
            })
            .collect();
        let new: Vec<NewDemonstration> = file
            .trajectories
            .iter()
            .zip(&rows)
            .map(|(t, (name, recorded_by, trajectory))| NewDemonstration {
                name,
                recorded_by,
                env: checked.env,
                map_name: checked.map_name.as_deref(),
                map_text: checked.map_text.as_deref(),
                steps: t.trajectory.len(),
                episode_return: t.trajectory.episode_return(),
                trajectory,
            })
            .collect();
        store.add_demonstrations(&session.0, &new)
    })
    .await?;
    Ok(Json(json!({ "saved": ids })))
}

/// The session's demonstrations (and those from before sessions).
pub async fn list(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Result<Json<Value>, ApiError> {
    let all = with_store(&state.store, move |store| store.demonstrations(&session.0)).await?;
    Ok(Json(json!({ "demonstrations": all })))
}

pub(crate) fn to_file(demonstrations: Vec<Demonstration>) -> Result<DemonstrationFile, ApiError> {
    let first = demonstrations
        .first()
        .ok_or(ApiError::NotFound("demonstration".into()))?;
    let (env, map, map_text) = (
        first.env.clone(),
        first.map_name.clone(),
        first.map_text.clone(),
    );
    if demonstrations
        .iter()
        .any(|d| d.env != env || d.map_text != map_text)
    {
        return Err(FieldError::new(
            "ids",
            json!(demonstrations.iter().map(|d| d.id).collect::<Vec<_>>()),
            "demonstrations of one environment and map",
            "an export holds one environment and map",
        )
        .into());
    }
    let trajectories = demonstrations
        .into_iter()
        .map(|d| {
            let trajectory: Trajectory = serde_json::from_str(&d.trajectory).map_err(|e| {
                ApiError::Internal(format!("demonstration {} is unreadable: {e}", d.id))
            })?;
            Ok(NamedTrajectory {
                name: Some(d.name),
                recorded_by: Some(d.recorded_by),
                trajectory,
            })
        })
        .collect::<Result<_, ApiError>>()?;
    Ok(DemonstrationFile {
        env,
        map,
        map_text,
        trajectories,
    })
}

/// Saved demonstrations, for a behavioral-cloning run to learn from.
pub(super) async fn for_a_run(
    state: &AppState,
    session: &Session,
    ids: &[i64],
) -> Result<Demonstrations, ApiError> {
    if ids.is_empty() {
        let error = "an empty list learns nothing; leave it out for the scripted expert";
        return Err(FieldError::new(
            "demonstrations",
            json!(ids),
            "ids of saved demonstrations",
            error,
        )
        .into());
    }
    for_learning(fetch(state, session, ids.to_vec()).await?)
}

/// Demonstrations of one environment and map, as a run learns from them.
fn for_learning(demonstrations: Vec<Demonstration>) -> Result<Demonstrations, ApiError> {
    let file = to_file(demonstrations)?;
    Ok(Demonstrations {
        env: Some(file.env.clone()),
        map_text: file.map_text.clone(),
        file: json!(file),
        trajectories: file
            .trajectories
            .into_iter()
            .map(|n| n.trajectory)
            .collect(),
    })
}

/// Demonstrations the class shared, for the instructor's run: those of these ids, which must
/// all be shared.
pub(crate) async fn shared_for_a_run(
    state: &AppState,
    ids: &[i64],
) -> Result<Demonstrations, ApiError> {
    let shared = with_store(&state.store, |store| store.shared_demonstrations()).await?;
    let chosen = ids
        .iter()
        .map(|&id| {
            shared
                .iter()
                .find(|(d, _)| d.id == id)
                .map(|(d, _)| d.clone())
                .ok_or_else(|| ApiError::NotFound(format!("shared demonstration {id}")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let allowed = "ids of demonstrations the class shared, of one environment and map";
    let Some(first) = chosen.first() else {
        return Err(FieldError::new("demonstrations", json!(ids), allowed, "none chosen").into());
    };
    if chosen
        .iter()
        .any(|d| (&d.env, &d.map_text) != (&first.env, &first.map_text))
    {
        let why = "they were recorded on different environments or maps";
        return Err(FieldError::new("demonstrations", json!(ids), allowed, why).into());
    }
    for_learning(chosen)
}

/// The session's demonstrations of these ids; another session's are not found.
async fn fetch(
    state: &AppState,
    session: &Session,
    ids: Vec<i64>,
) -> Result<Vec<Demonstration>, ApiError> {
    let owner = session.0.clone();
    let found = with_store(&state.store, move |store| {
        ids.iter()
            .map(|&id| store.demonstration(id, &owner).map(|d| (id, d)))
            .collect::<Result<Vec<_>, _>>()
    })
    .await?;
    found
        .into_iter()
        .map(|(id, d)| d.ok_or(ApiError::NotFound(format!("demonstration {id}"))))
        .collect()
}

/// GET /api/demonstrations/{id}[?format=npz]: one demonstration as an export file.
pub async fn get_one(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(id): Path<i64>,
    Query(query): Query<FormatQuery>,
) -> Result<Response, ApiError> {
    let file = to_file(fetch(&state, &session, vec![id]).await?)?;
    exported(file, query.format, &format!("demonstration-{id}"))
}

#[derive(Debug, Deserialize)]
pub struct ExportQuery {
    /// Comma-separated ids.
    ids: String,
    #[serde(default)]
    format: Format,
}

/// How an export is written: the project's JSON, or the imitation library's npz.
#[derive(Debug, Default, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    #[default]
    Json,
    Npz,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FormatQuery {
    #[serde(default)]
    format: Format,
}

/// An export file in `format`, downloaded as `name` with its extension.
fn exported(file: DemonstrationFile, format: Format, name: &str) -> Result<Response, ApiError> {
    let Format::Npz = format else {
        return Ok(Json(json!(file)).into_response());
    };
    let observations = observations_of(&file.env)?;
    let trajectories: Vec<Trajectory> = file
        .trajectories
        .into_iter()
        .map(|n| n.trajectory)
        .collect();
    let bytes = imitation_npz::write(&trajectories, observations)
        .map_err(|e| ApiError::Internal(format!("the npz could not be written: {e}")))?;
    Ok(super::attachment(
        "application/octet-stream",
        &format!("{name}.npz"),
        bytes,
    ))
}

/// GET /api/demonstrations/export?ids=1,2[&format=npz]: those demonstrations as one file.
pub async fn export(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Query(query): Query<ExportQuery>,
) -> Result<Response, ApiError> {
    let ids = query
        .ids
        .split(',')
        .map(|id| id.trim().parse::<i64>())
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| {
            FieldError::new(
                "ids",
                json!(query.ids),
                "comma-separated demonstration ids",
                e.to_string(),
            )
        })?;
    let file = to_file(fetch(&state, &session, ids).await?)?;
    exported(file, query.format, "demonstrations")
}

/// A change to a saved demonstration: its name, whether it is shared with the class, or both.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Change {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    shared: Option<bool>,
}

/// PATCH /api/demonstrations/{id}: renames it, or shares it with the class (or stops).
pub async fn change(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(id): Path<i64>,
    body: Result<Json<Change>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(change) = body.map_err(body_error)?;
    if change.name.is_none() && change.shared.is_none() {
        let allowed = "{\"name\": a new name} and/or {\"shared\": true or false}";
        return Err(FieldError::new("name", Value::Null, allowed, "nothing to change").into());
    }
    if let Some(name) = &change.name {
        check_name("name", name)?;
    }
    let (name, shared) = (change.name.clone(), change.shared);
    let found = with_store(&state.store, move |store| {
        let renamed = match &name {
            Some(name) => store.rename_demonstration(id, &session.0, name)?,
            None => true,
        };
        let shared = match shared {
            Some(shared) => store.share_demonstration(id, &session.0, shared)?,
            None => true,
        };
        Ok(renamed && shared)
    })
    .await?;
    if !found {
        return Err(ApiError::NotFound(format!("demonstration {id}")));
    }
    Ok(Json(
        json!({ "id": id, "name": change.name, "shared": change.shared }),
    ))
}

pub async fn delete(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(id): Path<i64>,
) -> Result<Json<Value>, ApiError> {
    let found = with_store(&state.store, move |store| {
        store.delete_demonstration(id, &session.0)
    })
    .await?;
    if !found {
        return Err(ApiError::NotFound(format!("demonstration {id}")));
    }
    Ok(Json(json!({ "deleted": id })))
}
