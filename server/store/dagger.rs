//! DAgger sessions with the student as the expert: the session (its environment, map, the
//! demonstrations it started from, parameters and seed), every state a round asks about, each
//! label the moment it is given, and each finished round's report. A session is rebuilt from
//! these rows alone.

use super::{Store, StoreError};
use rusqlite::{OptionalExtension, params};

#[derive(Debug, Clone, serde::Serialize)]
pub struct DaggerSession {
    pub id: i64,
    pub env: String,
    pub map_name: Option<String>,
    pub map_text: Option<String>,
    /// The demonstrations of round 1, as JSON trajectories.
    #[serde(skip)]
    pub demonstrations: String,
    /// The parameters, as a JSON object.
    #[serde(skip)]
    pub params: String,
    pub seed: i64,
    pub created_at: String,
}

/// A state a round asks about, and the student's answer once given.
#[derive(Debug, Clone, PartialEq)]
pub struct Query {
    pub round: usize,
    pub position: usize,
    /// The observation, as JSON.
    pub obs: String,
    pub action: Option<usize>,
}

pub struct NewDaggerSession<'a> {
    pub env: &'a str,
    pub map_name: Option<&'a str>,
    pub map_text: Option<&'a str>,
    pub demonstrations: &'a str,
    pub params: &'a str,
    pub seed: i64,
}

const SESSION_COLUMNS: &str =
    "id, env, map_name, map_text, demonstrations, params, seed, created_at";

fn session_row(row: &rusqlite::Row) -> rusqlite::Result<DaggerSession> {
    Ok(DaggerSession {
        id: row.get(0)?,
        env: row.get(1)?,
        map_name: row.get(2)?,
        map_text: row.get(3)?,
        demonstrations: row.get(4)?,
        params: row.get(5)?,
        seed: row.get(6)?,
        created_at: row.get(7)?,
    })
}

/// A round's report and the states of the round after it (none after the last), stored at
/// once. Storing a round twice (two tabs finishing it together) changes nothing.
fn store_round(
    transaction: &rusqlite::Transaction,
    session: i64,
    round: usize,
    report: &str,
    next: &[String],
) -> rusqlite::Result<()> {
    transaction.execute(
        "INSERT OR IGNORE INTO dagger_rounds (session, round, report) VALUES (?1, ?2, ?3)",
        params![session, round as i64, report],
    )?;
    for (position, obs) in next.iter().enumerate() {
        transaction.execute(
            "INSERT OR IGNORE INTO dagger_labels (session, round, position, obs)
             VALUES (?1, ?2, ?3, ?4)",
            params![session, round as i64 + 1, position as i64, obs],
        )?;
    }
    Ok(())
}

impl Store {
    /// A new session with round 1 (the demonstrations) reported and round 2's states to label.
    pub fn create_dagger_session(
        &self,
        owner: &str,
        new: &NewDaggerSession,
        first_report: &str,
        to_label: &[String],
    ) -> Result<i64, StoreError> {
        self.in_transaction(|transaction| {
            transaction.execute(
                "INSERT INTO dagger_sessions (env, map_name, map_text, demonstrations, params,
                     seed, created_at, owner)
                 VALUES (?1, ?2, ?3, ?4, ?5, ?6, datetime('now'), ?7)",
                params![
                    new.env,
                    new.map_name,
                    new.map_text,
                    new.demonstrations,
                    new.params,
                    new.seed,
                    owner
                ],
            )?;
            let id = transaction.last_insert_rowid();
            store_round(transaction, id, 1, first_report, to_label)?;
            Ok(id)
        })
    }

    /// `owner`'s DAgger session `id` (or one from before sessions).
    pub fn dagger_session(
        &self,
        id: i64,
        owner: &str,
    ) -> Result<Option<DaggerSession>, StoreError> {
        self.with(|c| {
            c.query_row(
                &format!(
                    "SELECT {SESSION_COLUMNS} FROM dagger_sessions WHERE id = ?1 AND owner IN (?2, '')"
                ),
                params![id, owner],
                session_row,
            )
            .optional()
        })
    }

    /// `owner`'s DAgger sessions (and those from before sessions), newest first.
    pub fn dagger_sessions(&self, owner: &str) -> Result<Vec<DaggerSession>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(&format!(
                "SELECT {SESSION_COLUMNS} FROM dagger_sessions WHERE owner IN (?1, '') ORDER BY id DESC"
            ))?;
            let rows = statement.query_map([owner], session_row)?;
            rows.collect()
        })
    }

    /// Every state asked about, in round and position order, with the answers given.
    pub fn dagger_queries(&self, session: i64) -> Result<Vec<Query>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(
                "SELECT round, position, obs, action FROM dagger_labels WHERE session = ?1
                 ORDER BY round, position",
            )?;
            let rows = statement.query_map([session], |row| {
                Ok(Query {
                    round: row.get::<_, i64>(0)? as usize,
                    position: row.get::<_, i64>(1)? as usize,
                    obs: row.get(2)?,
                    action: row.get::<_, Option<i64>>(3)?.map(|a| a as usize),
                })
            })?;
            rows.collect()
        })
    }

    /// The finished rounds' reports (JSON), in order.
    pub fn dagger_reports(&self, session: i64) -> Result<Vec<String>, StoreError> {
        self.with(|c| {
            let mut statement =
                c.prepare("SELECT report FROM dagger_rounds WHERE session = ?1 ORDER BY round")?;
            let rows = statement.query_map([session], |row| row.get(0))?;
            rows.collect()
        })
    }

    /// Saves the student's answer for one state; false when that state was already answered
    /// (or never asked).
    pub fn label_dagger_state(
        &self,
        session: i64,
        round: usize,
        position: usize,
        action: usize,
    ) -> Result<bool, StoreError> {
        self.with(|c| {
            c.execute(
                "UPDATE dagger_labels SET action = ?4, labelled_at = datetime('now')
                 WHERE session = ?1 AND round = ?2 AND position = ?3 AND action IS NULL",
                params![session, round as i64, position as i64, action as i64],
            )
            .map(|changed| changed > 0)
        })
    }

    /// A fully labelled round's report, and the next round's states to label.
    pub fn finish_dagger_round(
        &self,
        session: i64,
        round: usize,
        report: &str,
        next: &[String],
    ) -> Result<(), StoreError> {
        self.in_transaction(|transaction| store_round(transaction, session, round, report, next))
    }
}
