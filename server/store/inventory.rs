//! What each session keeps: all of one student's work, for their bundle, and a count of every
//! session's, for the instructor.

use super::{Demonstration, RecordingEntry, Store, StoreError};
use rusqlite::Connection;

/// One session's own rows (not those from before sessions, which are everyone's).
pub struct Owned {
    pub recordings: Vec<OwnedRecording>,
    pub demonstrations: Vec<Demonstration>,
    /// (name, text).
    pub maps: Vec<(String, String)>,
    /// (lab, name, query).
    pub presets: Vec<(String, String, String)>,
}

/// A run as its recording's entry keeps it, after the run may have left memory, with the
/// command line that reruns it (kept when it ended).
#[derive(Debug, Clone, serde::Serialize)]
pub struct OwnedRecording {
    #[serde(flatten)]
    pub entry: RecordingEntry,
    pub command: Option<String>,
}

/// How much of each kind one session keeps.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct Holdings {
    pub display_name: Option<String>,
    pub recordings: u64,
    pub demonstrations: u64,
    pub shared_demonstrations: u64,
    pub maps: u64,
    pub presets: u64,
    /// The recordings' ids, to measure their files.
    #[serde(skip)]
    pub recording_ids: Vec<String>,
}

impl Store {
    pub fn owned_by(&self, owner: &str) -> Result<Owned, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(&format!(
                "SELECT {}, command FROM recordings WHERE owner = ?1 ORDER BY started_at, id",
                super::RECORDING_COLUMNS
            ))?;
            let recordings = statement
                .query_map([owner], |row| {
                    Ok(OwnedRecording {
                        entry: super::recording_row(row)?,
                        command: row.get(10)?,
                    })
                })?
                .collect::<rusqlite::Result<_>>()?;
            let mut statement = c.prepare(&format!(
                "SELECT {} FROM demonstrations WHERE owner = ?1 ORDER BY id",
                super::DEMONSTRATION_COLUMNS
            ))?;
            let demonstrations = statement
                .query_map([owner], super::demonstration_row)?
                .collect::<rusqlite::Result<_>>()?;
            let mut statement =
                c.prepare("SELECT name, text FROM maps WHERE owner = ?1 ORDER BY name")?;
            let maps = statement
                .query_map([owner], |row| Ok((row.get(0)?, row.get(1)?)))?
                .collect::<rusqlite::Result<_>>()?;
            let mut statement = c.prepare(
                "SELECT lab, name, query FROM presets WHERE owner = ?1 ORDER BY lab, name",
            )?;
            let presets = statement
                .query_map([owner], |row| Ok((row.get(0)?, row.get(1)?, row.get(2)?)))?
                .collect::<rusqlite::Result<_>>()?;
            Ok(Owned {
                recordings,
                demonstrations,
                maps,
                presets,
            })
        })
    }

    /// Every session that keeps something, or has a name, with how much of each kind; keyed
    /// by session.
    pub fn holdings(&self) -> Result<std::collections::BTreeMap<String, Holdings>, StoreError> {
        let mut all = std::collections::BTreeMap::<String, Holdings>::new();
        self.with(|c| {
            let mut named = c.prepare("SELECT id, display_name FROM sessions")?;
            for row in named.query_map([], |row| Ok((row.get::<_, String>(0)?, row.get(1)?)))? {
                let (owner, name) = row?;
                all.entry(owner).or_default().display_name = Some(name);
            }
            let mut recordings = c.prepare("SELECT owner, id FROM recordings WHERE owner != ''")?;
            for row in recordings.query_map([], |row| Ok((row.get::<_, String>(0)?, row.get(1)?)))? {
                let (owner, id) = row?;
                let entry = all.entry(owner).or_default();
                entry.recordings += 1;
                entry.recording_ids.push(id);
            }
            let mut demonstrations = c.prepare(
                "SELECT owner, COUNT(*), SUM(shared) FROM demonstrations WHERE owner != '' GROUP BY owner",
            )?;
            for row in demonstrations.query_map([], |row| {
                Ok((row.get::<_, String>(0)?, row.get::<_, u64>(1)?, row.get::<_, u64>(2)?))
            })? {
                let (owner, count, shared) = row?;
                let entry = all.entry(owner).or_default();
                entry.demonstrations = count;
                entry.shared_demonstrations = shared;
            }
            for (owner, n) in count_by_owner(c, "maps")? {
                all.entry(owner).or_default().maps = n;
            }
            for (owner, n) in count_by_owner(c, "presets")? {
                all.entry(owner).or_default().presets = n;
            }
            Ok(())
        })?;
        Ok(all)
    }
}

/// (owner, rows) of a table, for the sessions that have any.
fn count_by_owner(c: &Connection, table: &str) -> rusqlite::Result<Vec<(String, u64)>> {
    let mut statement = c.prepare(&format!(
        "SELECT owner, COUNT(*) FROM {table} WHERE owner != '' GROUP BY owner"
    ))?;
    let rows = statement.query_map([], |row| Ok((row.get(0)?, row.get(1)?)))?;
    rows.collect()
}
