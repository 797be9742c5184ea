//! A student's evidence, as the tasks are checked on it: their ended runs (each read from its
//! folder, the same files whether the server kept them or a submission carries them), saved
//! demonstrations, DAgger sessions and answers.

use crate::runs::catalogue::RunRequest;
use crate::store::homework::{DaggerFacts, DemonstrationFacts, StoredRunResult};
use crate::store::{Store, StoreError};
use serde_json::Value;
use std::collections::BTreeMap;

/// Everything of one student's that a task can be completed by.
#[derive(Debug, Clone, Default)]
pub struct Evidence {
    pub runs: Vec<RunResult>,
    pub demonstrations: Vec<DemonstrationFacts>,
    pub dagger: Vec<DaggerFacts>,
    pub answers: BTreeMap<String, f64>,
}

impl Evidence {
    /// `owner`'s evidence as the store keeps it.
    pub fn of(store: &Store, owner: &str) -> Result<Evidence, StoreError> {
        let runs = store
            .run_results(owner)?
            .into_iter()
            .filter_map(|stored| RunResult::from_stored(&stored).ok())
            .collect();
        Ok(Evidence {
            runs,
            demonstrations: store.demonstration_facts(owner)?,
            dagger: store.dagger_facts(owner)?,
            answers: store.answers(owner)?,
        })
    }
}

/// One row of a run's metrics: its update, its progress (steps, sweeps, rounds) and the
/// scalars it reported at that update.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricRow {
    pub update: u64,
    pub progress: u64,
    pub scalars: BTreeMap<String, f64>,
}

/// An ended run, read from its folder.
#[derive(Debug, Clone)]
pub struct RunResult {
    pub id: String,
    pub request: RunRequest,
    /// Every parameter's value at the start.
    pub started_with: BTreeMap<String, f64>,
    /// How many times a parameter was changed while it trained.
    pub changes: usize,
    /// finished, stopped or failed.
    pub state: String,
    pub rows: Vec<MetricRow>,
    /// The text of the shipped-or-drawn map it ran on (gridworld).
    pub map_text: Option<String>,
    /// It learned from the student's own demonstrations.
    pub own_demonstrations: bool,
    pub recording_key: Option<String>,
}

impl RunResult {
    fn from_stored(stored: &StoredRunResult) -> Result<RunResult, String> {
        let mut run = RunResult::from_folder(&stored.id, &stored.files)?;
        run.recording_key = stored.recording_key.clone();
        Ok(run)
    }

    /// A run from the files of its folder (`config.json`, `metrics.csv`, `summary.json`, ...),
    /// or which file is missing or unreadable.
    pub fn from_folder(id: &str, files: &BTreeMap<String, String>) -> Result<RunResult, String> {
        let read = |name: &str| -> Result<Value, String> {
            let text = files
                .get(name)
                .ok_or_else(|| format!("{name} is missing"))?;
            serde_json::from_str(text).map_err(|e| format!("{name} is not JSON: {e}"))
        };
        let config = read("config.json")?;
        let summary = read("summary.json")?;
        let request: RunRequest = serde_json::from_value(config["request"].clone())
            .map_err(|e| format!("config.json's request: {e}"))?;
        let started_with = serde_json::from_value(config["started_with"].clone())
            .map_err(|e| format!("config.json's started_with: {e}"))?;
        let metrics = files
            .get("metrics.csv")
            .ok_or_else(|| "metrics.csv is missing".to_string())?;
        Ok(RunResult {
            id: id.to_string(),
            request,
            started_with,
            changes: config["changes"].as_array().map_or(0, Vec::len),
            state: summary["state"].as_str().unwrap_or_default().to_string(),
            rows: parse_metrics(metrics)?,
            map_text: files.get("map.txt").cloned(),
            own_demonstrations: files.contains_key("demonstrations.json"),
            recording_key: None,
        })
    }

    /// The run's seed.
    pub fn seed(&self) -> u64 {
        self.request.seed
    }

    /// The last value of `scalar` it reported, at the last update that reported it.
    pub fn last(&self, scalar: &str) -> Option<f64> {
        self.rows
            .iter()
            .rev()
            .find_map(|row| row.scalars.get(scalar).copied())
    }

    /// The progress at the first update where `met` holds of `scalar`.
    pub fn first_progress_where(&self, scalar: &str, met: impl Fn(f64) -> bool) -> Option<u64> {
        self.rows
            .iter()
            .find(|row| row.scalars.get(scalar).is_some_and(|&v| met(v)))
            .map(|row| row.progress)
    }

    /// How far it got: the progress of its last update.
    pub fn final_progress(&self) -> u64 {
        self.rows.last().map_or(0, |row| row.progress)
    }
}

/// A metrics CSV as `runs::export` writes it: `update`, the progress column, then one column
/// per declared scalar, empty where a scalar did not apply.
pub fn parse_metrics(csv: &str) -> Result<Vec<MetricRow>, String> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines
        .next()
        .ok_or("metrics.csv is empty")?
        .split(',')
        .collect();
    if header.len() < 2 || header[0] != "update" {
        return Err("metrics.csv does not start with update and the progress".into());
    }
    let mut rows = Vec::new();
    for (line_number, line) in lines.enumerate().filter(|(_, l)| !l.is_empty()) {
        let bad = |why: &str| format!("metrics.csv line {}: {why}", line_number + 2);
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != header.len() {
            return Err(bad("not as many cells as the header"));
        }
        let whole = |cell: &str| cell.parse::<u64>().map_err(|_| bad("not a whole number"));
        let mut scalars = BTreeMap::new();
        for (name, cell) in header[2..].iter().zip(&cells[2..]) {
            if !cell.is_empty() {
                let value = cell.parse::<f64>().map_err(|_| bad("not a number"))?;
                scalars.insert(name.to_string(), value);
            }
        }
        rows.push(MetricRow {
            update: whole(cells[0])?,
            progress: whole(cells[1])?,
            scalars,
        });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_are_read_by_column_and_empty_cells_are_absent() {
        let rows =
            parse_metrics("update,steps,return,kl\n1,2048,,0.01\n2,4096,22.5,0.02\n").unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0].scalars.get("return"), None);
        assert_eq!(rows[1].progress, 4096);
        assert_eq!(rows[1].scalars["return"], 22.5);
        assert!(
            parse_metrics("update,steps,return\n1,2048,x\n")
                .unwrap_err()
                .contains("line 2")
        );
    }
}
