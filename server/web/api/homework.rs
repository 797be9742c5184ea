//! The homework of the requesting session: every task's state (checked here, on the
//! session's own evidence), an answer to a task that takes a number, and the submission a
//! student on their own machine hands in. No request can set a task's state.

use super::{ApiError, blocking, body_error, storage_error};
use crate::error::FieldError;
use crate::homework::TaskState;
use crate::homework::evidence::Evidence;
use crate::homework::grading::Item;
use crate::homework::submission::{Submission, this_machine};
use crate::web::AppState;
use crate::web::session::Session;
use axum::extract::rejection::JsonRejection;
use axum::extract::{Path, State};
use axum::response::Response;
use axum::{Extension, Json};
use serde::Deserialize;
use serde_json::{Value, json};

/// Who follows an item's link: the student opens their own pages, the instructor the
/// evidence endpoint.
#[derive(Clone, Copy, PartialEq)]
pub enum Reader {
    Student,
    Instructor,
}

/// Where an item of evidence opens.
fn href(item: &Item, reader: Reader) -> Option<String> {
    match (item.kind, reader) {
        ("run", _) => item
            .recording_key
            .as_ref()
            .map(|key| format!("/recordings/{}.rrd?key={key}", item.id)),
        ("demonstration", Reader::Student) => Some("/lab/demonstrate".into()),
        ("dagger", Reader::Student) => Some("/lab/dagger".into()),
        ("demonstration" | "dagger", Reader::Instructor) => Some(format!(
            "/api/instructor/evidence/{}/{}",
            item.kind, item.id
        )),
        _ => None,
    }
}

/// A task's state as JSON, its evidence with the links `reader` follows.
pub fn task_json(task: &TaskState, reader: Reader) -> Value {
    let mut row = json!(task);
    row["evidence"] = task
        .verdict
        .evidence
        .iter()
        .map(|item| {
            let mut linked = json!(item);
            linked["href"] = json!(href(item, reader));
            linked
        })
        .collect();
    row
}

/// The session's tasks, graded on its evidence.
async fn graded(state: &AppState, owner: &str) -> Result<Vec<TaskState>, ApiError> {
    let (store, homework, owner) = (
        state.store.clone(),
        state.homework.clone(),
        owner.to_string(),
    );
    blocking(move || {
        let evidence = Evidence::of(&store, &owner).map_err(storage_error)?;
        Ok(homework.grade(&evidence))
    })
    .await
}

/// `GET /api/homework`: the assignment, each task with its state for this session, and the
/// session's display name (null without one), which a submission carries.
pub async fn show(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Result<Json<Value>, ApiError> {
    let tasks = graded(&state, &session.0).await?;
    let (store, owner) = (state.store.clone(), session.0.clone());
    let student = blocking(move || store.display_name(&owner).map_err(storage_error)).await?;
    let assignment = &state.homework.assignment;
    Ok(Json(json!({
        "title": assignment.title,
        "student": student,
        "points": tasks.iter().map(TaskState::earned).sum::<u32>(),
        "total": assignment.total_points(),
        "tasks": tasks.iter().map(|t| task_json(t, Reader::Student)).collect::<Vec<_>>(),
    })))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Answer {
    value: f64,
}

/// `POST /api/homework/{task}/answer {"value": number}`: keeps the session's answer and says
/// whether the server's own computation agrees.
pub async fn answer(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
    Path(task): Path<String>,
    body: Result<Json<Answer>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(Answer { value }) = body.map_err(body_error)?;
    state.homework.answer_task(&task).map_err(|why| {
        FieldError::new(
            "task",
            json!(task),
            "the id of a task that takes a number",
            why,
        )
    })?;
    if !value.is_finite() {
        return Err(
            FieldError::new("value", json!(value), "a finite number", "not a number").into(),
        );
    }
    let (store, owner, id) = (state.store.clone(), session.0.clone(), task.clone());
    blocking(move || store.save_answer(&owner, &id, value).map_err(storage_error)).await?;
    let tasks = graded(&state, &session.0).await?;
    let graded = tasks
        .iter()
        .find(|t| t.id == task)
        .expect("the task is the assignment's");
    Ok(Json(task_json(graded, Reader::Student)))
}

/// The session's evidence as a submission: every ended run's folder, its demonstrations and
/// DAgger sessions as export files, its answers, and this machine.
fn submission_of(state: &AppState, owner: &str) -> Result<Submission, ApiError> {
    let store = &state.store;
    let student = store
        .display_name(owner)
        .map_err(storage_error)?
        .ok_or_else(|| {
            ApiError::Conflict(
                "a submission carries your name: save one on the homework page (/homework) first"
                    .into(),
            )
        })?;
    let runs = store
        .run_results(owner)
        .map_err(storage_error)?
        .into_iter()
        .map(|run| (run.id, run.files))
        .collect();
    let mut demonstrations = std::collections::BTreeMap::new();
    for demonstration in store.owned_by(owner).map_err(storage_error)?.demonstrations {
        let id = demonstration.id;
        demonstrations.insert(
            id,
            json!(super::demonstrations::to_file(vec![demonstration])?),
        );
    }
    let mut dagger = std::collections::BTreeMap::new();
    for session in store.dagger_facts(owner).map_err(storage_error)? {
        let file = crate::runs::student_dagger::export(store, owner, session.id)?;
        dagger.insert(session.id, file);
    }
    Ok(Submission {
        student,
        made_on: this_machine(),
        runs,
        demonstrations,
        dagger,
        answers: store.answers(owner).map_err(storage_error)?,
    })
}

/// `GET /api/homework/submission`: the zip a student hands in, which the instructor's server
/// (or `policylab homework check`) verifies by rerunning every run.
pub async fn submission(
    State(state): State<AppState>,
    Extension(session): Extension<Session>,
) -> Result<Response, ApiError> {
    let tasks = graded(&state, &session.0).await?;
    let zip = blocking(move || {
        submission_of(&state, &session.0)?
            .to_zip(&tasks)
            .map_err(|e| ApiError::Internal(format!("the submission could not be written: {e}")))
    })
    .await?;
    Ok(super::attachment(
        "application/zip",
        "policylab-submission.zip",
        zip,
    ))
}
