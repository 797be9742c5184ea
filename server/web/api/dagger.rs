//! DAgger with the student as the expert: `POST /api/dagger` starts a session from saved
//! demonstrations, `GET /api/dagger/{id}` shows it (its finished rounds and the next state to
//! label), `POST /api/dagger/{id}/labels` saves one answer (synced before the reply) and, when it
//! completes a round, retrains the learner and asks about the next round's states. Everything is
//! in the store, so a closed tab or a restarted server resumes where the student stopped.

use super::demonstrations::for_a_run;
use super::theory::params_of;
use super::{ApiError, blocking, body_error, storage_error};
use crate::error::FieldError;
use crate::recording::{RecordingTarget, RunDescription};
use crate::store::dagger::{DaggerSession, NewDaggerSession, Query};
use crate::store::{RunOutcome, Store};
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::{Extension, Json};
use labs::env::gridworld::GridMap;
use labs::imitation::bc::Dataset;
use labs::imitation::job::SCALARS;
use labs::imitation::student::{self, StudentDagger};
use labs::job::JobOutline;
use labs::job::StepReport;
use serde::Deserialize;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::sync::Arc;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NewSession {
    /// Saved demonstrations (ids), all of one environment and map: round 1.
    demonstrations: Vec<i64>,
    #[serde(default)]
    params: BTreeMap<String, f64>,
    #[serde(default)]
    seed: u64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Label {
    round: usize,
    position: usize,
    action: usize,
}

/// The engine's session for a stored one.
fn rebuild(session: &DaggerSession) -> Result<StudentDagger, ApiError> {
    let unreadable =
        |e: String| ApiError::Internal(format!("DAgger session {} is unreadable: {e}", session.id));
    let given: BTreeMap<String, f64> =
        serde_json::from_str(&session.params).map_err(|e| unreadable(e.to_string()))?;
    let params = params_of(student::schema(session.env == "gridworld"), &given)
        .map_err(|e| unreadable(e.error))?;
    let demonstrations =
        serde_json::from_str(&session.demonstrations).map_err(|e| unreadable(e.to_string()))?;
    let map_text = session
        .map_text
        .as_deref()
        .filter(|_| session.env == "gridworld");
    StudentDagger::on(map_text, demonstrations, &params, session.seed as u64).map_err(unreadable)
}

/// The labels given so far, in order.
fn labels_of(queries: &[Query]) -> Result<Dataset, ApiError> {
    let mut labels = Dataset::default();
    for query in queries {
        if let Some(action) = query.action {
            let obs = serde_json::from_str(&query.obs)
                .map_err(|e| ApiError::Internal(format!("a stored state is unreadable: {e}")))?;
            labels.push(obs, action);
        }
    }
    Ok(labels)
}

fn as_json(states: &[Vec<f32>]) -> Vec<String> {
    states.iter().map(|s| json!(s).to_string()).collect()
}

/// The requesting session's DAgger session `id`; another's is not found.
fn find(store: &Store, owner: &str, id: i64) -> Result<DaggerSession, ApiError> {
    store
        .dagger_session(id, owner)
        .map_err(storage_error)?
        .ok_or_else(|| ApiError::NotFound(format!("DAgger session {id}")))
}

/// What a page shows: the session, its finished rounds, and the next state to label (null when
/// every round is done).
fn view(store: &Store, owner: &str, id: i64) -> Result<Value, ApiError> {
    let session = find(store, owner, id)?;
    let queries = store.dagger_queries(id).map_err(storage_error)?;
    let rounds: Vec<Value> = store
        .dagger_reports(id)
        .map_err(storage_error)?
        .iter()
        .map(|r| serde_json::from_str(r).unwrap_or(Value::Null))
        .collect();
    let pending = queries.iter().find(|q| q.action.is_none()).map(|next| {
        let this_round = queries.iter().filter(|q| q.round == next.round);
        let (asked, labelled) = this_round.fold((0, 0), |(asked, labelled), q| {
            (asked + 1, labelled + usize::from(q.action.is_some()))
        });
        let obs: Value = serde_json::from_str(&next.obs).unwrap_or(Value::Null);
        json!({ "round": next.round, "position": next.position, "obs": obs,
                "asked": asked, "labelled": labelled })
    });
    let params: Value = serde_json::from_str(&session.params).unwrap_or(Value::Null);
    let mut shown = json!(session);
    shown["params"] = params;
    shown["rounds"] = json!(rounds);
    shown["pending"] = json!(pending);
    Ok(shown)
}

/// `POST /api/dagger`: a session from saved demonstrations, with round 1 (behavioral cloning
/// of them) reported and round 2's states to label.
pub async fn create(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
    body: Result<Json<NewSession>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(request) = body.map_err(body_error)?;
    let demonstrations = for_a_run(&state, &visitor, &request.demonstrations).await?;
    let owner = visitor.0.clone();
    let env = demonstrations.env.clone().unwrap_or_default();
    let params = params_of(student::schema(env == "gridworld"), &request.params)?;
    let store = Arc::clone(&state.store);
    let map_name = demonstrations.file["map"].as_str().map(str::to_string);
    let ids = json!(request.demonstrations);
    let id = blocking(move || {
        let trajectories = json!(demonstrations.trajectories).to_string();
        let map_text = demonstrations.map_text.as_deref();
        let given = demonstrations.trajectories.clone();
        let dagger = StudentDagger::on(map_text, given, &params, request.seed).map_err(|e| {
            let allowed = "demonstrations a learner can start from";
            FieldError::new("demonstrations", ids, allowed, e)
        })?;
        let none = Dataset::default();
        let first = json!(dagger.report(1, &none, 0)).to_string();
        let to_label = as_json(&dagger.states_to_label(2, &none));
        let named: BTreeMap<&str, f64> = params.iter().collect();
        let new = NewDaggerSession {
            env: &env,
            map_name: map_name.as_deref(),
            map_text,
            demonstrations: &trajectories,
            params: &json!(named).to_string(),
            seed: request.seed as i64,
        };
        store
            .create_dagger_session(&owner, &new, &first, &to_label)
            .map_err(storage_error)
    })
    .await?;
    Ok(Json(view(&state.store, &visitor.0, id)?))
}

/// `GET /api/dagger/{id}`.
pub async fn show(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
    Path(id): Path<i64>,
) -> Result<Json<Value>, ApiError> {
    let store = Arc::clone(&state.store);
    Ok(Json(blocking(move || view(&store, &visitor.0, id)).await?))
}

/// `GET /api/dagger/{id}/export`: the session as a file `policylab dagger --student FILE`
/// replays: its environment, map, parameters, seed and demonstrations, and the states and
/// answers of every finished round after the first.
pub async fn export(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
    Path(id): Path<i64>,
) -> Result<Json<Value>, ApiError> {
    let store = Arc::clone(&state.store);
    let file = blocking(move || {
        let session = find(&store, &visitor.0, id)?;
        let queries = store.dagger_queries(id).map_err(storage_error)?;
        let finished = store.dagger_reports(id).map_err(storage_error)?.len();
        let rounds: Vec<Value> = (2..=finished)
            .map(|round| {
                let labels: Vec<Value> = queries
                    .iter()
                    .filter(|q| q.round == round)
                    .map(|q| {
                        let obs: Value = serde_json::from_str(&q.obs).unwrap_or(Value::Null);
                        json!({ "obs": obs, "action": q.action })
                    })
                    .collect();
                json!({ "round": round, "labels": labels })
            })
            .collect();
        let parse = |text: &str| serde_json::from_str::<Value>(text).unwrap_or(Value::Null);
        Ok(json!({
            "env": session.env, "map": session.map_name, "map_text": session.map_text,
            "params": parse(&session.params), "seed": session.seed,
            "demonstrations": parse(&session.demonstrations), "rounds": rounds,
        }))
    })
    .await?;
    Ok(Json(file))
}

/// `GET /api/dagger`: the requesting session's DAgger sessions, newest first.
pub async fn list(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
) -> Result<Json<Value>, ApiError> {
    let store = Arc::clone(&state.store);
    let sessions =
        blocking(move || store.dagger_sessions(&visitor.0).map_err(storage_error)).await?;
    Ok(Json(json!({ "sessions": sessions })))
}

/// Why `label` cannot be taken for `session` (whose stored states are `queries`), if it cannot.
fn check_label(dagger: &StudentDagger, queries: &[Query], label: &Label) -> Result<(), ApiError> {
    let refuse = |field: &str, value: usize, allowed: String, why: &str| -> ApiError {
        FieldError::new(field, json!(value), allowed, why).into()
    };
    if label.action >= dagger.n_actions() {
        let allowed = format!("0 to {}", dagger.n_actions() - 1);
        return Err(refuse("action", label.action, allowed, "no such action"));
    }
    let current = queries.iter().find(|q| q.action.is_none()).map(|q| q.round);
    let Some(current) = current else {
        return Err(ApiError::Conflict(
            "every round of this session is done".into(),
        ));
    };
    if label.round != current {
        let why = "labels go to the round under way";
        return Err(refuse("round", label.round, current.to_string(), why));
    }
    match queries
        .iter()
        .find(|q| q.round == label.round && q.position == label.position)
    {
        None => {
            let asked = queries.iter().filter(|q| q.round == current).count();
            let allowed = format!("0 to {}", asked - 1);
            Err(refuse(
                "position",
                label.position,
                allowed,
                "the round asks no such state",
            ))
        }
        Some(q) if q.action.is_some() => Err(ApiError::Conflict(format!(
            "state {} of round {} is already labelled",
            label.position, label.round
        ))),
        Some(_) => Ok(()),
    }
}

/// `POST /api/dagger/{id}/labels`: one answer, saved before the reply; the round's last answer
/// also retrains and measures the learner and asks about the next round.
pub async fn label(
    State(state): State<AppState>,
    Extension(visitor): Extension<Session>,
    Path(id): Path<i64>,
    body: Result<Json<Label>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(label) = body.map_err(body_error)?;
    let store = Arc::clone(&state.store);
    let recording = state.runs.recording().cloned();
    let shown = blocking(move || {
        let owner = &visitor.0;
        let session = find(&store, owner, id)?;
        let dagger = rebuild(&session)?;
        let queries = store.dagger_queries(id).map_err(storage_error)?;
        check_label(&dagger, &queries, &label)?;
        let saved = store
            .label_dagger_state(id, label.round, label.position, label.action)
            .map_err(storage_error)?;
        if !saved {
            return Err(ApiError::Conflict(
                "that state was labelled meanwhile".into(),
            ));
        }
        let queries = store.dagger_queries(id).map_err(storage_error)?;
        let round_done = queries
            .iter()
            .filter(|q| q.round == label.round)
            .all(|q| q.action.is_some());
        if round_done {
            let labels = labels_of(&queries)?;
            let asked = queries.iter().filter(|q| q.round == label.round).count();
            let report = json!(dagger.report(label.round, &labels, asked)).to_string();
            let next = if label.round < dagger.rounds() {
                as_json(&dagger.states_to_label(label.round + 1, &labels))
            } else {
                Vec::new()
            };
            store
                .finish_dagger_round(id, label.round, &report, &next)
                .map_err(storage_error)?;
            if next.is_empty() {
                record(&store, recording.as_ref(), owner, &session)?;
            }
        }
        view(&store, owner, id)
    })
    .await?;
    Ok(Json(shown))
}

/// A finished session as a Rerun recording (`dagger-session-ID`), one step per round, listed
/// with the runs' recordings.
fn record(
    store: &Store,
    target: Option<&RecordingTarget>,
    owner: &str,
    session: &DaggerSession,
) -> Result<(), ApiError> {
    let Some(target) = target else {
        return Ok(());
    };
    let reports: Vec<Value> = store
        .dagger_reports(session.id)
        .map_err(storage_error)?
        .iter()
        .map(|r| serde_json::from_str(r).unwrap_or(Value::Null))
        .collect();
    let steps: Vec<StepReport> = reports
        .iter()
        .map(|report| StepReport {
            progress: report["round"].as_u64().unwrap_or(0),
            scalars: SCALARS.iter().map(|s| report[s.name].as_f64()).collect(),
            detail: report.clone(),
            views: Vec::new(),
            logs: Vec::new(),
            ended: None,
        })
        .collect();
    let outline = JobOutline {
        progress: "rounds",
        scalars: SCALARS.to_vec(),
        views: Vec::new(),
    };
    let (id, name) = (
        format!("dagger-session-{}", session.id),
        format!(
            "{} dagger with you as the expert, session {}",
            session.env, session.id
        ),
    );
    let config = json!({ "session": session, "params": serde_json::from_str::<Value>(&session.params).unwrap_or(Value::Null) });
    let grid = session
        .map_text
        .as_deref()
        .and_then(|t| GridMap::parse(t).ok());
    let description = RunDescription {
        id: &id,
        name: &name,
        config: &config,
        outline: &outline,
        grid: grid.as_ref(),
    };
    target.record_all(&description, &steps).map_err(|e| {
        ApiError::Internal(format!("the session is saved; its recording failed: {e}"))
    })?;
    let lab = format!("{} dagger (you as the expert)", session.env);
    let config = config.to_string();
    let new = crate::store::NewRecording {
        id: &id,
        name: &name,
        lab: &lab,
        config: &config,
    };
    store
        .add_recording(owner, &new)
        .and_then(|()| {
            let outcome = RunOutcome {
                state: "finished",
                steps: Some(reports.len() as u64),
                final_return: reports.last().and_then(|r| r["learner_return"].as_f64()),
                command: None,
            };
            store.finish_recording(&id, &outcome)
        })
        .map_err(storage_error)
}
