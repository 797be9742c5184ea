//! DAgger with the student as the expert, as sessions kept in the store: a session starts from
//! saved demonstrations (round 1 clones them), each label is saved before anything else
//! happens, and the answer that completes a round retrains the learner, measures it and asks
//! about the next round's states. Each finished round is a step of the session's Rerun
//! recording, streamed as it ends (from round 1, when the session starts); the last round's
//! finishes it. The web's handlers only translate to and from these.

use crate::error::FieldError;
use crate::recording::{OpenRecordings, Recorder, RecordingTarget, RunDescription};
use crate::store::dagger::{DaggerSession, NewDaggerSession, Query};
use crate::store::{RunOutcome, Store, StoreError};
use labs::env::gridworld::GridMap;
use labs::imitation::bc::Dataset;
use labs::imitation::job::{GRID_VIEWS, SCALARS};
use labs::imitation::student::{self, StudentDagger};
use labs::imitation::trajectory::Trajectory;
use labs::job::{JobOutline, StepReport, View};
use labs::params::ParamValues;
use serde_json::{Value, json};
use std::collections::BTreeMap;

/// Why a student's DAgger request was not taken: its input, the session's state, or the
/// server's side.
#[derive(Debug, thiserror::Error)]
pub enum DaggerError {
    #[error("{}", .0.error)]
    BadInput(#[from] FieldError),
    #[error("no DAgger session {0}")]
    NotFound(i64),
    /// The request is fine, but the session's state does not allow it.
    #[error("{0}")]
    Conflict(String),
    #[error(transparent)]
    Store(#[from] StoreError),
    /// What the store holds cannot be read back, or the recording failed.
    #[error("{0}")]
    Failed(String),
}

/// One answer: the action for the state at `position` of `round`.
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Label {
    pub round: usize,
    pub position: usize,
    pub action: usize,
}

/// A student's parameters: the defaults of the student schema on the environment, with the
/// given ones set.
pub fn params_for(
    on_gridworld: bool,
    given: &BTreeMap<String, f64>,
) -> Result<ParamValues, FieldError> {
    super::catalogue::with_params(student::schema(on_gridworld), given)
}

/// Where a session starts: saved demonstrations of one environment and map, with their ids.
pub struct Start<'a> {
    pub owner: &'a str,
    pub env: &'a str,
    pub map_name: Option<&'a str>,
    pub map_text: Option<&'a str>,
    pub demonstrations: Vec<Trajectory>,
    pub ids: Value,
    pub params: ParamValues,
    pub seed: u64,
}

/// Where sessions are recorded: the recordings' files (and proxy) and those open.
#[derive(Clone, Copy)]
pub struct SessionRecording<'a> {
    pub target: &'a RecordingTarget,
    pub open: &'a OpenRecordings,
}

/// A new session: round 1 (behavioral cloning of the demonstrations) reported and round 2's
/// states asked, and its recording begun; its id.
pub fn start(
    store: &Store,
    recording: Option<SessionRecording>,
    start: Start,
) -> Result<i64, DaggerError> {
    let owner = start.owner;
    let trajectories = json!(start.demonstrations).to_string();
    let dagger = StudentDagger::on(
        start.map_text,
        start.demonstrations,
        &start.params,
        start.seed,
    )
    .map_err(|e| {
        let allowed = "demonstrations a learner can start from";
        FieldError::new("demonstrations", start.ids, allowed, e)
    })?;
    let none = Dataset::default();
    let first = json!(dagger.report(1, &none, 0)).to_string();
    let to_label = as_json(&dagger.states_to_label(2, &none));
    let named: BTreeMap<&str, f64> = start.params.iter().collect();
    let new = NewDaggerSession {
        env: start.env,
        map_name: start.map_name,
        map_text: start.map_text,
        demonstrations: &trajectories,
        params: &json!(named).to_string(),
        seed: start.seed as i64,
    };
    let id = store.create_dagger_session(start.owner, &new, &first, &to_label)?;
    let session = find(store, owner, id)?;
    record_round(store, recording, owner, &session, &dagger, &[])?;
    Ok(id)
}

/// Takes one answer, saved before anything else; the round's last answer also retrains and
/// measures the learner and asks about the next round, and the session's last one records it.
pub fn label(
    store: &Store,
    recording: Option<SessionRecording>,
    owner: &str,
    id: i64,
    label: &Label,
) -> Result<(), DaggerError> {
    let session = find(store, owner, id)?;
    let dagger = rebuild(&session)?;
    let queries = store.dagger_queries(id)?;
    check_label(&dagger, &queries, label)?;
    if !store.label_dagger_state(id, label.round, label.position, label.action)? {
        return Err(DaggerError::Conflict(
            "that state was labelled meanwhile".into(),
        ));
    }
    let queries = store.dagger_queries(id)?;
    let this_round = || queries.iter().filter(|q| q.round == label.round);
    if !this_round().all(|q| q.action.is_some()) {
        return Ok(());
    }
    let labels = labels_of(&queries)?;
    let report = json!(dagger.report(label.round, &labels, this_round().count())).to_string();
    let next = if label.round < dagger.rounds() {
        as_json(&dagger.states_to_label(label.round + 1, &labels))
    } else {
        Vec::new()
    };
    store.finish_dagger_round(id, label.round, &report, &next)?;
    record_round(store, recording, owner, &session, &dagger, &queries)
}

/// The session as a file `policylab dagger --student FILE` replays: its environment, map,
/// parameters, seed and demonstrations, and the states and answers of every finished round
/// after the first.
pub fn export(store: &Store, owner: &str, id: i64) -> Result<Value, DaggerError> {
    let session = find(store, owner, id)?;
    let queries = store.dagger_queries(id)?;
    let finished = store.dagger_reports(id)?.len();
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
}

/// The engine's session for a stored one.
fn rebuild(session: &DaggerSession) -> Result<StudentDagger, DaggerError> {
    let unreadable = |e: String| {
        DaggerError::Failed(format!("DAgger session {} is unreadable: {e}", session.id))
    };
    let given: BTreeMap<String, f64> =
        serde_json::from_str(&session.params).map_err(|e| unreadable(e.to_string()))?;
    let params = params_for(session.env == "gridworld", &given).map_err(|e| unreadable(e.error))?;
    let demonstrations =
        serde_json::from_str(&session.demonstrations).map_err(|e| unreadable(e.to_string()))?;
    let map_text = session
        .map_text
        .as_deref()
        .filter(|_| session.env == "gridworld");
    StudentDagger::on(map_text, demonstrations, &params, session.seed as u64).map_err(unreadable)
}

/// The labels given so far, in order.
fn labels_of(queries: &[Query]) -> Result<Dataset, DaggerError> {
    let mut labels = Dataset::default();
    for query in queries {
        if let Some(action) = query.action {
            let obs = serde_json::from_str(&query.obs)
                .map_err(|e| DaggerError::Failed(format!("a stored state is unreadable: {e}")))?;
            labels.push(obs, action);
        }
    }
    Ok(labels)
}

fn as_json(states: &[Vec<f32>]) -> Vec<String> {
    states.iter().map(|s| json!(s).to_string()).collect()
}

/// The requesting session's DAgger session `id`; another's is not found.
fn find(store: &Store, owner: &str, id: i64) -> Result<DaggerSession, DaggerError> {
    store
        .dagger_session(id, owner)?
        .ok_or(DaggerError::NotFound(id))
}

/// What a page shows: the session, its finished rounds, and the next state to label (null when
/// every round is done).
pub fn view(store: &Store, owner: &str, id: i64) -> Result<Value, DaggerError> {
    let session = find(store, owner, id)?;
    let queries = store.dagger_queries(id)?;
    let rounds: Vec<Value> = store
        .dagger_reports(id)?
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

/// Why `label` cannot be taken for `session` (whose stored states are `queries`), if it cannot.
fn check_label(
    dagger: &StudentDagger,
    queries: &[Query],
    label: &Label,
) -> Result<(), DaggerError> {
    let refuse = |field: &str, value: usize, allowed: String, why: &str| -> DaggerError {
        FieldError::new(field, json!(value), allowed, why).into()
    };
    if label.action >= dagger.n_actions() {
        let allowed = format!("0 to {}", dagger.n_actions() - 1);
        return Err(refuse("action", label.action, allowed, "no such action"));
    }
    let current = queries.iter().find(|q| q.action.is_none()).map(|q| q.round);
    let Some(current) = current else {
        return Err(DaggerError::Conflict(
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
        Some(q) if q.action.is_some() => Err(DaggerError::Conflict(format!(
            "state {} of round {} is already labelled",
            label.position, label.round
        ))),
        Some(_) => Ok(()),
    }
}

fn recording_id(session: &DaggerSession) -> String {
    format!("dagger-session-{}", session.id)
}

/// The round that just ended as the next step of the session's recording, listed with the
/// runs' recordings; the last round finishes it. A recording not open (the first round, or the
/// first since the server restarted) is started and given every earlier round first.
fn record_round(
    store: &Store,
    recording: Option<SessionRecording>,
    owner: &str,
    session: &DaggerSession,
    dagger: &StudentDagger,
    queries: &[Query],
) -> Result<(), DaggerError> {
    let Some(recording) = recording else {
        return Ok(());
    };
    let id = recording_id(session);
    let reports: Vec<Value> = store
        .dagger_reports(session.id)?
        .iter()
        .map(|r| serde_json::from_str(r).unwrap_or(Value::Null))
        .collect();
    let (recorder, logged) = match recording.open.get(&id) {
        Some(recorder) => (recorder, reports.len().saturating_sub(1)),
        None => (open(store, recording, owner, session)?, 0),
    };
    for (round, report) in reports.iter().enumerate().skip(logged) {
        let step = step_of(dagger, round + 1, report, queries)?;
        recorder.log_step(round as u64 + 1, &step, &SCALARS);
    }
    recording.open.keep(&id, recorder);
    if reports.len() < dagger.rounds() {
        return Ok(());
    }
    recording.open.finish(&id);
    let outcome = RunOutcome {
        state: "finished",
        steps: Some(reports.len() as u64),
        final_return: reports.last().and_then(|r| r["learner_return"].as_f64()),
        command: None,
    };
    Ok(store.finish_recording(&id, &outcome)?)
}

/// A finished round as a step: its report's scalars and, on a gridworld, the learner on the
/// map with the states labelled up to that round framed.
fn step_of(
    dagger: &StudentDagger,
    round: usize,
    report: &Value,
    queries: &[Query],
) -> Result<StepReport, DaggerError> {
    let earlier: Vec<Query> = queries
        .iter()
        .filter(|q| q.round <= round)
        .cloned()
        .collect();
    let views = dagger
        .learner_on_the_map(round, &labels_of(&earlier)?)
        .map(|layers| (GRID_VIEWS[0].name, View::Grid(layers)))
        .into_iter()
        .collect();
    Ok(StepReport {
        progress: round as u64,
        scalars: SCALARS.iter().map(|s| report[s.name].as_f64()).collect(),
        detail: report.clone(),
        views,
        logs: Vec::new(),
        ended: None,
    })
}

/// The session's recording begun and listed (again, after a restart).
fn open(
    store: &Store,
    recording: SessionRecording,
    owner: &str,
    session: &DaggerSession,
) -> Result<Recorder, DaggerError> {
    let id = recording_id(session);
    let name = format!(
        "{} dagger with you as the expert, session {}",
        session.env, session.id
    );
    let config = json!({ "session": session, "params": serde_json::from_str::<Value>(&session.params).unwrap_or(Value::Null) });
    let grid = session
        .map_text
        .as_deref()
        .and_then(|t| GridMap::parse(t).ok());
    let outline = JobOutline {
        progress: "rounds",
        scalars: SCALARS.to_vec(),
        views: if grid.is_some() {
            GRID_VIEWS.to_vec()
        } else {
            Vec::new()
        },
    };
    let description = RunDescription {
        id: &id,
        name: &name,
        config: &config,
        outline: &outline,
        grid: grid.as_ref(),
    };
    let recorder = recording.target.start(&description).map_err(|e| {
        DaggerError::Failed(format!("the session is saved; its recording failed: {e}"))
    })?;
    let lab = format!("{} dagger (you as the expert)", session.env);
    let config = config.to_string();
    let new = crate::store::NewRecording {
        id: &id,
        name: &name,
        lab: &lab,
        config: &config,
    };
    store.add_recording(owner, &new)?;
    Ok(recorder)
}
