//! The instructor's grade sheet: every session with a name or any evidence, and every
//! imported submission, one column per task, each cell graded by the server on that
//! student's evidence and linked to it; the same sheet as CSV for a learning-management
//! system; the import of submissions, verified by rerunning their runs; and the evidence a
//! cell links to.

use super::AppState;
use super::api::homework::{Reader, task_json};
use super::api::{ApiError, blocking, storage_error};
use super::instructor::instructor_only;
use crate::homework::TaskState;
use crate::homework::evidence::Evidence;
use crate::homework::submission::{Submission, verify};
use crate::store::homework::EvidenceKind;
use axum::Json;
use axum::body::Bytes;
use axum::extract::{Path, State};
use axum::http::HeaderMap;
use axum::response::Response;
use serde_json::{Value, json};

/// One row of the sheet: a student, how their work came in, and a cell per task (the task's
/// state, its evidence and the points it earned).
struct Row {
    student: String,
    /// None for a session's row; a submission's verified or refused.
    verified: Option<bool>,
    refused: Vec<String>,
    cells: Vec<Value>,
}

impl Row {
    fn earned(cell: &Value) -> u64 {
        cell["earned"].as_u64().unwrap_or(0)
    }

    fn points(&self) -> u64 {
        self.cells.iter().map(Row::earned).sum()
    }

    /// The student as the CSV names them: a submission says so, and whether it verified.
    fn name(&self) -> String {
        match self.verified {
            None => self.student.clone(),
            Some(true) => format!("{} (submission, verified)", self.student),
            Some(false) => format!("{} (submission, refused)", self.student),
        }
    }
}

/// A task's cell: its state and evidence, with the links `reader` follows, and its points.
fn cell(task: &TaskState, reader: Option<Reader>) -> Value {
    let mut cell = match reader {
        Some(reader) => task_json(task, reader),
        None => json!(task),
    };
    cell["earned"] = json!(task.earned());
    cell
}

/// Every row: the sessions by name (unnamed ones numbered), then the submissions in the order
/// they were imported (graded on what verified: a run that did not reproduce earns nothing).
fn rows(state: &AppState) -> Result<Vec<Row>, ApiError> {
    let store = &state.store;
    let mut rows = Vec::new();
    let mut unnamed = 0;
    for (owner, name) in store.students().map_err(storage_error)? {
        let evidence = Evidence::of(store, &owner).map_err(storage_error)?;
        let student = name.unwrap_or_else(|| {
            unnamed += 1;
            format!("(unnamed session {unnamed})")
        });
        let tasks = state.homework.grade(&evidence);
        rows.push(Row {
            student,
            verified: None,
            refused: Vec::new(),
            cells: tasks
                .iter()
                .map(|t| cell(t, Some(Reader::Instructor)))
                .collect(),
        });
    }
    rows.sort_by_key(|row| row.student.to_lowercase());
    for submission in store.submissions().map_err(storage_error)? {
        let report: Value = serde_json::from_str(&submission.report).map_err(|e| {
            ApiError::Internal(format!("submission {}'s report: {e}", submission.id))
        })?;
        rows.push(Row {
            student: submission.student,
            verified: Some(submission.verified),
            refused: serde_json::from_value(report["refused"].clone()).unwrap_or_default(),
            cells: report["cells"].as_array().cloned().unwrap_or_default(),
        });
    }
    Ok(rows)
}

/// `GET /api/instructor/gradebook`: the sheet, each cell with its state and linked evidence.
pub async fn sheet(
    State(state): State<AppState>,
    headers: HeaderMap,
) -> Result<Json<Value>, ApiError> {
    instructor_only(&state, &headers)?;
    let homework = state.homework.clone();
    let rows = blocking(move || rows(&state)).await?;
    let tasks: Vec<Value> = homework
        .assignment
        .tasks
        .iter()
        .map(|t| json!({ "id": t.id, "lab": t.lab, "points": t.points }))
        .collect();
    let students: Vec<Value> = rows
        .iter()
        .map(|row| {
            json!({
                "student": row.student, "name": row.name(), "verified": row.verified,
                "refused": row.refused, "cells": row.cells, "points": row.points(),
            })
        })
        .collect();
    Ok(Json(json!({
        "title": homework.assignment.title,
        "tasks": tasks,
        "total": homework.assignment.total_points(),
        "students": students,
    })))
}

/// `GET /api/instructor/gradebook.csv`: one row per student, one column per task (the points
/// earned), then the total.
pub async fn csv(State(state): State<AppState>, headers: HeaderMap) -> Result<Response, ApiError> {
    instructor_only(&state, &headers)?;
    let homework = state.homework.clone();
    let text = blocking(move || {
        let rows = rows(&state)?;
        let mut writer = csv::Writer::from_writer(Vec::new());
        let failed = |e: csv::Error| ApiError::Internal(format!("the grade sheet's CSV: {e}"));
        let mut header = vec!["student".to_string()];
        header.extend(homework.assignment.tasks.iter().map(|t| t.id.clone()));
        header.push("total".into());
        writer.write_record(&header).map_err(failed)?;
        for row in &rows {
            let mut record = vec![row.name()];
            record.extend(row.cells.iter().map(|cell| Row::earned(cell).to_string()));
            record.push(row.points().to_string());
            writer.write_record(&record).map_err(failed)?;
        }
        let bytes = writer
            .into_inner()
            .map_err(|e| ApiError::Internal(format!("the grade sheet's CSV: {e}")))?;
        Ok(String::from_utf8(bytes).expect("the CSV is of strings"))
    })
    .await?;
    Ok(super::api::attachment(
        "text/csv; charset=utf-8",
        "gradebook.csv",
        text,
    ))
}

/// `POST /api/instructor/submissions` with a submission's zip as the body: verified here by
/// rerunning its runs, kept whether it verified or not, and its report returned.
pub async fn import(
    State(state): State<AppState>,
    headers: HeaderMap,
    zip: Bytes,
) -> Result<Json<Value>, ApiError> {
    instructor_only(&state, &headers)?;
    let submission = Submission::from_zip(&zip).map_err(|why| {
        crate::error::FieldError::new("body", Value::Null, "a submission's zip", why)
    })?;
    let policylab = std::env::current_exe().map_err(|e| {
        ApiError::Internal(format!(
            "cannot find the policylab binary to rerun runs: {e}"
        ))
    })?;
    let (store, homework) = (state.store.clone(), state.homework.clone());
    let report = blocking(move || {
        let report = verify(&submission, &homework, &policylab);
        let mut kept = json!(report);
        kept["cells"] = report.tasks.iter().map(|t| cell(t, None)).collect();
        let text = kept.to_string();
        store
            .add_submission(&report.student, report.verified, &text)
            .map_err(storage_error)?;
        Ok(report)
    })
    .await?;
    Ok(Json(json!(report)))
}

/// `GET /api/instructor/evidence/{kind}/{id}`: a demonstration (as its export file) or a
/// DAgger session (as its export) that a cell links to, whoever saved it.
pub async fn evidence(
    State(state): State<AppState>,
    headers: HeaderMap,
    Path((kind, id)): Path<(String, i64)>,
) -> Result<Json<Value>, ApiError> {
    instructor_only(&state, &headers)?;
    let kind = match kind.as_str() {
        "demonstration" => EvidenceKind::Demonstration,
        "dagger" => EvidenceKind::Dagger,
        _ => return Err(ApiError::NotFound(format!("kind of evidence '{kind}'"))),
    };
    let store = state.store.clone();
    let file = blocking(move || {
        let missing = || ApiError::NotFound(format!("evidence {id}"));
        let owner = store
            .owner_of(kind, id)
            .map_err(storage_error)?
            .ok_or_else(missing)?;
        match kind {
            EvidenceKind::Demonstration => {
                let saved = store.demonstration(id, &owner).map_err(storage_error)?;
                let saved = saved.ok_or_else(missing)?;
                Ok(json!(super::api::demonstrations::to_file(vec![saved])?))
            }
            EvidenceKind::Dagger => Ok(crate::runs::student_dagger::export(&store, &owner, id)?),
        }
    })
    .await?;
    Ok(Json(file))
}
