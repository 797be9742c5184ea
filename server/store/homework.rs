//! Homework's evidence as the store keeps it: each run's folder as it ended, each answer a
//! student gave, and the submissions imported from students' own machines.

use super::{Store, StoreError};
use rusqlite::{OptionalExtension, params};
use std::collections::BTreeMap;

/// A run's folder as its bundle holds it (file name to text), kept when the run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct StoredRunResult {
    pub id: String,
    pub files: BTreeMap<String, String>,
    /// The key that opens its recording, while the recording is listed.
    pub recording_key: Option<String>,
}

/// A saved demonstration, as much as a task asks of it.
#[derive(Debug, Clone, PartialEq)]
pub struct DemonstrationFacts {
    pub id: i64,
    pub name: String,
    pub env: String,
    pub map_name: Option<String>,
    pub episode_return: f64,
}

/// A DAgger session with the student as the expert, and how many rounds it has finished
/// (the first, cloning the demonstrations, included).
#[derive(Debug, Clone, PartialEq)]
pub struct DaggerFacts {
    pub id: i64,
    pub env: String,
    pub map_name: Option<String>,
    pub finished_rounds: usize,
}

/// A submission from a student's own machine, as the instructor imported it.
#[derive(Debug, Clone, PartialEq)]
pub struct StoredSubmission {
    pub id: i64,
    pub student: String,
    pub verified: bool,
    /// The verification's report (JSON).
    pub report: String,
    pub imported_at: String,
}

impl Store {
    /// Keeps a run's folder as it ended; a run ends once.
    pub fn save_run_result(
        &self,
        id: &str,
        owner: &str,
        files: &BTreeMap<String, String>,
    ) -> Result<(), StoreError> {
        let files = serde_json::to_string(files).expect("file maps serialise");
        self.with(|c| {
            c.execute(
                "INSERT OR REPLACE INTO run_results (id, owner, files, ended_at)
                 VALUES (?1, ?2, ?3, datetime('now'))",
                params![id, owner, files],
            )
            .map(|_| ())
        })
    }

    /// `owner`'s ended runs, oldest first.
    pub fn run_results(&self, owner: &str) -> Result<Vec<StoredRunResult>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(
                "SELECT r.id, r.files, recordings.key FROM run_results r
                 LEFT JOIN recordings ON recordings.id = r.id
                 WHERE r.owner = ?1 ORDER BY r.ended_at, r.rowid",
            )?;
            let rows = statement.query_map([owner], |row| {
                let files: String = row.get(1)?;
                Ok(StoredRunResult {
                    id: row.get(0)?,
                    files: serde_json::from_str(&files).unwrap_or_default(),
                    recording_key: row.get(2)?,
                })
            })?;
            rows.collect()
        })
    }

    /// `owner`'s own saved demonstrations (not those from before sessions), oldest first.
    pub fn demonstration_facts(&self, owner: &str) -> Result<Vec<DemonstrationFacts>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(
                "SELECT id, name, env, map_name, episode_return FROM demonstrations
                 WHERE owner = ?1 ORDER BY id",
            )?;
            let rows = statement.query_map([owner], |row| {
                Ok(DemonstrationFacts {
                    id: row.get(0)?,
                    name: row.get(1)?,
                    env: row.get(2)?,
                    map_name: row.get(3)?,
                    episode_return: row.get(4)?,
                })
            })?;
            rows.collect()
        })
    }

    /// `owner`'s own DAgger sessions, oldest first, with their finished rounds.
    pub fn dagger_facts(&self, owner: &str) -> Result<Vec<DaggerFacts>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(
                "SELECT s.id, s.env, s.map_name, COUNT(r.round) FROM dagger_sessions s
                 LEFT JOIN dagger_rounds r ON r.session = s.id
                 WHERE s.owner = ?1 GROUP BY s.id ORDER BY s.id",
            )?;
            let rows = statement.query_map([owner], |row| {
                Ok(DaggerFacts {
                    id: row.get(0)?,
                    env: row.get(1)?,
                    map_name: row.get(2)?,
                    finished_rounds: row.get::<_, i64>(3)? as usize,
                })
            })?;
            rows.collect()
        })
    }

    /// Keeps `owner`'s answer to a task, replacing the one before.
    pub fn save_answer(&self, owner: &str, task: &str, value: f64) -> Result<(), StoreError> {
        self.with(|c| {
            c.execute(
                "INSERT INTO homework_answers (owner, task, value, answered_at)
                 VALUES (?1, ?2, ?3, datetime('now'))
                 ON CONFLICT (owner, task) DO UPDATE SET value = excluded.value,
                     answered_at = excluded.answered_at",
                params![owner, task, value],
            )
            .map(|_| ())
        })
    }

    /// `owner`'s answers by task.
    pub fn answers(&self, owner: &str) -> Result<BTreeMap<String, f64>, StoreError> {
        self.with(|c| {
            let mut statement =
                c.prepare("SELECT task, value FROM homework_answers WHERE owner = ?1")?;
            let rows = statement.query_map([owner], |row| Ok((row.get(0)?, row.get(1)?)))?;
            rows.collect()
        })
    }

    /// Every session with a name or any homework evidence, with the name it goes by.
    pub fn students(&self) -> Result<Vec<(String, Option<String>)>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(
                "SELECT owner, (SELECT display_name FROM sessions WHERE id = owner) FROM (
                     SELECT id AS owner FROM sessions
                     UNION SELECT owner FROM run_results
                     UNION SELECT owner FROM demonstrations
                     UNION SELECT owner FROM dagger_sessions
                     UNION SELECT owner FROM homework_answers)
                 WHERE owner != '' ORDER BY owner",
            )?;
            let rows = statement.query_map([], |row| Ok((row.get(0)?, row.get(1)?)))?;
            rows.collect()
        })
    }

    pub fn add_submission(
        &self,
        student: &str,
        verified: bool,
        report: &str,
    ) -> Result<i64, StoreError> {
        self.with(|c| {
            c.execute(
                "INSERT INTO submissions (student, verified, report, imported_at)
                 VALUES (?1, ?2, ?3, datetime('now'))",
                params![student, verified, report],
            )?;
            Ok(c.last_insert_rowid())
        })
    }

    /// Every imported submission, oldest first.
    pub fn submissions(&self) -> Result<Vec<StoredSubmission>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(
                "SELECT id, student, verified, report, imported_at FROM submissions ORDER BY id",
            )?;
            let rows = statement.query_map([], |row| {
                Ok(StoredSubmission {
                    id: row.get(0)?,
                    student: row.get(1)?,
                    verified: row.get(2)?,
                    report: row.get(3)?,
                    imported_at: row.get(4)?,
                })
            })?;
            rows.collect()
        })
    }
}

impl Store {
    /// The session that saved demonstration or DAgger session `id`, for the instructor's
    /// links to evidence.
    pub fn owner_of(&self, kind: EvidenceKind, id: i64) -> Result<Option<String>, StoreError> {
        let table = match kind {
            EvidenceKind::Demonstration => "demonstrations",
            EvidenceKind::Dagger => "dagger_sessions",
        };
        self.with(|c| {
            c.query_row(
                &format!("SELECT owner FROM {table} WHERE id = ?1"),
                [id],
                |row| row.get(0),
            )
            .optional()
        })
    }
}

/// The saved items an instructor's link can open.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EvidenceKind {
    Demonstration,
    Dagger,
}
