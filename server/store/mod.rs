//! What users save: gridworld maps and presets, in an embedded SQLite database in the data
//! directory. Every write is committed with full sync before the caller is told it is saved.

pub mod dagger;
pub mod homework;
pub mod inventory;

use rusqlite::{Connection, OptionalExtension, params};
use std::path::Path;
use std::sync::Mutex;

/// The schema's history, oldest first: a database at `PRAGMA user_version = n` has had the
/// first n applied. Never edit one that has shipped; add the next.
const MIGRATIONS: [&str; 9] = [
    "CREATE TABLE IF NOT EXISTS maps (name TEXT PRIMARY KEY, text TEXT NOT NULL, saved_at TEXT NOT NULL);
     CREATE TABLE IF NOT EXISTS presets (lab TEXT NOT NULL, name TEXT NOT NULL, query TEXT NOT NULL,
         saved_at TEXT NOT NULL, PRIMARY KEY (lab, name));
     CREATE TABLE IF NOT EXISTS recordings (id TEXT PRIMARY KEY, name TEXT NOT NULL, lab TEXT NOT NULL,
         config TEXT NOT NULL, started_at TEXT NOT NULL);",
    "ALTER TABLE recordings ADD COLUMN ended_at TEXT;
     ALTER TABLE recordings ADD COLUMN outcome TEXT;
     ALTER TABLE recordings ADD COLUMN steps INTEGER;
     ALTER TABLE recordings ADD COLUMN final_return REAL;",
    "CREATE TABLE demonstrations (id INTEGER PRIMARY KEY AUTOINCREMENT, name TEXT NOT NULL,
         recorded_by TEXT NOT NULL, env TEXT NOT NULL, map_name TEXT, map_text TEXT,
         steps INTEGER NOT NULL, episode_return REAL NOT NULL, trajectory TEXT NOT NULL,
         saved_at TEXT NOT NULL);",
    "CREATE TABLE dagger_sessions (id INTEGER PRIMARY KEY AUTOINCREMENT, env TEXT NOT NULL,
         map_name TEXT, map_text TEXT, demonstrations TEXT NOT NULL, params TEXT NOT NULL,
         seed INTEGER NOT NULL, created_at TEXT NOT NULL);
     CREATE TABLE dagger_labels (session INTEGER NOT NULL, round INTEGER NOT NULL,
         position INTEGER NOT NULL, obs TEXT NOT NULL, action INTEGER, labelled_at TEXT,
         PRIMARY KEY (session, round, position));
     CREATE TABLE dagger_rounds (session INTEGER NOT NULL, round INTEGER NOT NULL,
         report TEXT NOT NULL, PRIMARY KEY (session, round));",
    // Everything belongs to a session ('' for what was saved before sessions: everyone's, and
    // read-only); maps and presets are named within their session; recordings have a key that
    // opens them without the session's cookie (for the Rerun viewer, on another port).
    "ALTER TABLE recordings ADD COLUMN owner TEXT NOT NULL DEFAULT '';
     ALTER TABLE recordings ADD COLUMN key TEXT;
     ALTER TABLE demonstrations ADD COLUMN owner TEXT NOT NULL DEFAULT '';
     ALTER TABLE dagger_sessions ADD COLUMN owner TEXT NOT NULL DEFAULT '';
     CREATE TABLE owned_maps (owner TEXT NOT NULL, name TEXT NOT NULL, text TEXT NOT NULL,
         saved_at TEXT NOT NULL, PRIMARY KEY (owner, name));
     INSERT INTO owned_maps SELECT '', name, text, saved_at FROM maps;
     DROP TABLE maps;
     ALTER TABLE owned_maps RENAME TO maps;
     CREATE TABLE owned_presets (owner TEXT NOT NULL, lab TEXT NOT NULL, name TEXT NOT NULL,
         query TEXT NOT NULL, saved_at TEXT NOT NULL, PRIMARY KEY (owner, lab, name));
     INSERT INTO owned_presets SELECT '', lab, name, query, saved_at FROM presets;
     DROP TABLE presets;
     ALTER TABLE owned_presets RENAME TO presets;",
    "CREATE TABLE sessions (id TEXT PRIMARY KEY, display_name TEXT NOT NULL,
         named_at TEXT NOT NULL);",
    // A demonstration its student shared with the class, for the instructor to pool.
    "ALTER TABLE demonstrations ADD COLUMN shared INTEGER NOT NULL DEFAULT 0;",
    // The command line that reruns a run, kept when it ends: a student's bundle carries it
    // after the run has left memory.
    "ALTER TABLE recordings ADD COLUMN command TEXT;",
    // Homework's evidence: each run's folder as it ended (kept when its recording is removed),
    // each task's answer, and the submissions imported from students' own machines.
    "CREATE TABLE run_results (id TEXT PRIMARY KEY, owner TEXT NOT NULL, files TEXT NOT NULL,
         ended_at TEXT NOT NULL);
     CREATE TABLE homework_answers (owner TEXT NOT NULL, task TEXT NOT NULL, value REAL NOT NULL,
         answered_at TEXT NOT NULL, PRIMARY KEY (owner, task));
     CREATE TABLE submissions (id INTEGER PRIMARY KEY AUTOINCREMENT, student TEXT NOT NULL,
         verified INTEGER NOT NULL, report TEXT NOT NULL, imported_at TEXT NOT NULL);",
];

/// Applies the migrations the database has not had yet, each in one transaction.
fn migrate(connection: &Connection) -> rusqlite::Result<()> {
    let applied: usize = connection.query_row("PRAGMA user_version", [], |row| row.get(0))?;
    for (version, migration) in MIGRATIONS.iter().enumerate().skip(applied) {
        connection.execute_batch(&format!(
            "BEGIN; {migration} PRAGMA user_version = {}; COMMIT;",
            version + 1
        ))?;
    }
    Ok(())
}

/// The database file inside a data directory.
pub const DATABASE: &str = "policylab.sqlite";

pub struct Store {
    connection: Mutex<Connection>,
}

#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Preset {
    pub lab: String,
    pub name: String,
    /// The lab page's query string: the whole configuration.
    pub query: String,
    pub builtin: bool,
}

/// Why the store failed: never the user's input, always the server's side.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("cannot create the data directory {path}: {source}")]
    DataDirectory {
        path: String,
        source: std::io::Error,
    },
    #[error("cannot open or prepare {path}: {source}")]
    Open {
        path: String,
        source: rusqlite::Error,
    },
    #[error("database: {0}")]
    Database(#[from] rusqlite::Error),
    #[error("the database lock was poisoned")]
    Poisoned,
}

impl Store {
    pub fn open(data_dir: &Path) -> Result<Store, StoreError> {
        std::fs::create_dir_all(data_dir).map_err(|source| StoreError::DataDirectory {
            path: data_dir.display().to_string(),
            source,
        })?;
        let path = data_dir.join(DATABASE);
        let cannot_open = |source| StoreError::Open {
            path: path.display().to_string(),
            source,
        };
        let connection = Connection::open(&path).map_err(cannot_open)?;
        connection
            .execute_batch("PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL;")
            .and_then(|()| migrate(&connection))
            .map_err(cannot_open)?;
        Ok(Store {
            connection: Mutex::new(connection),
        })
    }

    /// `work` in one transaction, committed (with full sync) only if all of it succeeds.
    fn in_transaction<T>(
        &self,
        work: impl FnOnce(&rusqlite::Transaction) -> rusqlite::Result<T>,
    ) -> Result<T, StoreError> {
        let mut connection = self.connection.lock().map_err(|_| StoreError::Poisoned)?;
        let transaction = connection.transaction()?;
        let done = work(&transaction)?;
        transaction.commit()?;
        Ok(done)
    }

    fn with<T>(
        &self,
        work: impl FnOnce(&Connection) -> rusqlite::Result<T>,
    ) -> Result<T, StoreError> {
        let connection = self.connection.lock().map_err(|_| StoreError::Poisoned)?;
        Ok(work(&connection)?)
    }

    /// The name a session goes by, replacing the one it had.
    pub fn set_display_name(&self, session: &str, name: &str) -> Result<(), StoreError> {
        self.with(|c| {
            c.execute(
                "INSERT INTO sessions (id, display_name, named_at) VALUES (?1, ?2, datetime('now'))
                 ON CONFLICT (id) DO UPDATE SET display_name = excluded.display_name,
                     named_at = excluded.named_at",
                [session, name],
            )
            .map(|_| ())
        })
    }

    pub fn display_name(&self, session: &str) -> Result<Option<String>, StoreError> {
        self.with(|c| {
            c.query_row(
                "SELECT display_name FROM sessions WHERE id = ?1",
                [session],
                |row| row.get(0),
            )
            .optional()
        })
    }

    pub fn save_map(&self, owner: &str, name: &str, text: &str) -> Result<(), StoreError> {
        self.with(|c| {
            c.execute(
                "INSERT INTO maps (owner, name, text, saved_at) VALUES (?1, ?2, ?3, datetime('now'))
                 ON CONFLICT (owner, name) DO UPDATE SET text = excluded.text, saved_at = excluded.saved_at",
                params![owner, name, text],
            )
            .map(|_| ())
        })
    }

    /// `owner`'s map of that name, or else the one saved under it before sessions.
    pub fn map(&self, owner: &str, name: &str) -> Result<Option<String>, StoreError> {
        self.with(|c| {
            c.query_row(
                "SELECT text FROM maps WHERE name = ?2 AND owner IN (?1, '')
                 ORDER BY owner = '' LIMIT 1",
                [owner, name],
                |row| row.get(0),
            )
            .optional()
        })
    }

    /// The maps `owner` sees, by name: its own, and those saved before sessions that it has no
    /// map of the same name for.
    pub fn maps(&self, owner: &str) -> Result<Vec<(String, String)>, StoreError> {
        let mut maps: Vec<(String, String)> = self.with(|c| {
            let mut statement = c.prepare(
                "SELECT name, text FROM maps WHERE owner IN (?1, '') ORDER BY name, owner = ''",
            )?;
            let rows = statement.query_map([owner], |row| Ok((row.get(0)?, row.get(1)?)))?;
            rows.collect()
        })?;
        maps.dedup_by(|later, first| later.0 == first.0);
        Ok(maps)
    }

    pub fn save_preset(
        &self,
        owner: &str,
        lab: &str,
        name: &str,
        query: &str,
    ) -> Result<(), StoreError> {
        self.with(|c| {
            c.execute(
                "INSERT INTO presets (owner, lab, name, query, saved_at) VALUES (?1, ?2, ?3, ?4, datetime('now'))
                 ON CONFLICT (owner, lab, name) DO UPDATE SET query = excluded.query, saved_at = excluded.saved_at",
                params![owner, lab, name, query],
            )
            .map(|_| ())
        })
    }

    /// The presets of `lab` that `owner` sees: its own and those saved before sessions.
    pub fn presets(&self, owner: &str, lab: &str) -> Result<Vec<Preset>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(
                "SELECT name, query FROM presets WHERE lab = ?2 AND owner IN (?1, '')
                 ORDER BY name, owner = ''",
            )?;
            let rows = statement.query_map([owner, lab], |row| {
                Ok(Preset {
                    lab: lab.to_string(),
                    name: row.get(0)?,
                    query: row.get(1)?,
                    builtin: false,
                })
            })?;
            rows.collect()
        })
    }
}

/// A run's recording as the recordings page lists it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RecordingEntry {
    pub id: String,
    /// Opens the recording's file without its session's cookie (None for recordings from
    /// before sessions, which are everyone's).
    pub key: Option<String>,
    pub name: String,
    pub lab: String,
    pub config: String,
    pub started_at: String,
    /// When and how the run ended, its progress (environment steps, sweeps) and last mean
    /// return; None while it runs.
    pub ended_at: Option<String>,
    pub outcome: Option<String>,
    pub steps: Option<u64>,
    pub final_return: Option<f64>,
}

pub(super) const RECORDING_COLUMNS: &str =
    "id, name, lab, config, started_at, ended_at, outcome, steps, final_return, key";

pub(super) fn recording_row(row: &rusqlite::Row) -> rusqlite::Result<RecordingEntry> {
    Ok(RecordingEntry {
        id: row.get(0)?,
        key: row.get(9)?,
        name: row.get(1)?,
        lab: row.get(2)?,
        config: row.get(3)?,
        started_at: row.get(4)?,
        ended_at: row.get(5)?,
        outcome: row.get(6)?,
        steps: row.get(7)?,
        final_return: row.get(8)?,
    })
}

/// What a new recording is.
pub struct NewRecording<'a> {
    pub id: &'a str,
    pub name: &'a str,
    pub lab: &'a str,
    pub config: &'a str,
}

/// How a run ended, for its recording's entry, and the command line that reruns it.
pub struct RunOutcome<'a> {
    pub state: &'a str,
    pub steps: Option<u64>,
    pub final_return: Option<f64>,
    pub command: Option<&'a str>,
}

impl Store {
    /// Lists a new recording of `owner`'s, with a random key that opens its file.
    pub fn add_recording(&self, owner: &str, new: &NewRecording) -> Result<(), StoreError> {
        let key = crate::random_id();
        self.with(|c| {
            c.execute(
                "INSERT OR REPLACE INTO recordings (id, name, lab, config, started_at, owner, key)
                 VALUES (?1, ?2, ?3, ?4, datetime('now'), ?5, ?6)",
                params![new.id, new.name, new.lab, new.config, owner, key],
            )
            .map(|_| ())
        })
    }

    /// Whether the recording `id` may be opened by `owner` or with `key`: its owner's, one from
    /// before sessions, or the right key.
    pub fn may_open_recording(
        &self,
        id: &str,
        owner: &str,
        key: Option<&str>,
    ) -> Result<bool, StoreError> {
        let found: Option<(String, Option<String>)> = self.with(|c| {
            c.query_row(
                "SELECT owner, key FROM recordings WHERE id = ?1",
                [id],
                |row| Ok((row.get(0)?, row.get(1)?)),
            )
            .optional()
        })?;
        Ok(found.is_some_and(|(by, right_key)| {
            by.is_empty() || by == owner || (key.is_some() && key == right_key.as_deref())
        }))
    }

    /// Runs that were live when the server last stopped without ending them (a crash, kill -9)
    /// are marked interrupted; their recordings hold what was flushed. How many there were.
    pub fn mark_interrupted(&self) -> Result<usize, StoreError> {
        self.with(|c| {
            c.execute(
                "UPDATE recordings SET ended_at = datetime('now'), outcome = 'interrupted'
                 WHERE ended_at IS NULL",
                [],
            )
        })
    }

    pub fn finish_recording(&self, id: &str, outcome: &RunOutcome) -> Result<(), StoreError> {
        self.with(|c| {
            c.execute(
                "UPDATE recordings SET ended_at = datetime('now'), outcome = ?2, steps = ?3,
                     final_return = ?4, command = ?5 WHERE id = ?1",
                params![
                    id,
                    outcome.state,
                    outcome.steps,
                    outcome.final_return,
                    outcome.command
                ],
            )
            .map(|_| ())
        })
    }

    /// The recordings `owner` sees, newest first: its own and those from before sessions.
    pub fn recordings(&self, owner: &str) -> Result<Vec<RecordingEntry>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(&format!(
                "SELECT {RECORDING_COLUMNS} FROM recordings WHERE owner IN (?1, '')
                 ORDER BY started_at DESC, id DESC"
            ))?;
            let rows = statement.query_map([owner], recording_row)?;
            rows.collect()
        })
    }

    /// Removes `owner`'s recording from the list; false when it has none of that id.
    pub fn remove_recording(&self, id: &str, owner: &str) -> Result<bool, StoreError> {
        self.with(|c| {
            c.execute(
                "DELETE FROM recordings WHERE id = ?1 AND owner = ?2",
                [id, owner],
            )
            .map(|n| n > 0)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saved_maps_and_presets_survive_reopening() {
        let dir = tempfile::tempdir().unwrap();
        {
            let store = Store::open(dir.path()).unwrap();
            store.save_map("me", "room", "S.G\n").unwrap();
            store.save_map("me", "room", "S..G\n").unwrap();
            store
                .save_preset("me", "ppo", "wide clip", "clip_eps=0.8")
                .unwrap();
        }
        let store = Store::open(dir.path()).unwrap();
        assert_eq!(
            store.map("me", "room").unwrap().as_deref(),
            Some("S..G\n"),
            "the last save wins"
        );
        assert_eq!(store.maps("me").unwrap().len(), 1);
        assert_eq!(store.map("me", "hall").unwrap(), None);
        assert_eq!(store.presets("me", "ppo").unwrap()[0].query, "clip_eps=0.8");
        assert!(store.presets("me", "gae").unwrap().is_empty());
        // Another session has the same names to itself.
        assert_eq!(store.map("you", "room").unwrap(), None);
        assert!(store.presets("you", "ppo").unwrap().is_empty());
    }

    #[test]
    fn a_database_of_the_first_schema_is_migrated_and_keeps_its_rows() {
        let dir = tempfile::tempdir().unwrap();
        {
            let old = Connection::open(dir.path().join("policylab.sqlite")).unwrap();
            old.execute_batch(MIGRATIONS[0]).unwrap();
            old.execute(
                "INSERT INTO recordings VALUES ('run-1', 'cartpole ppo-clip seed 0', 'ppo', '{}', '2026-12-01 10:00:00')",
                [],
            )
            .unwrap();
            old.execute(
                "INSERT INTO maps VALUES ('hall', 'S.G\n', '2026-12-01 10:00:00')",
                [],
            )
            .unwrap();
        }
        let store = Store::open(dir.path()).unwrap();
        let outcome = RunOutcome {
            state: "finished",
            steps: Some(4096),
            final_return: Some(87.5),
            command: None,
        };
        store.finish_recording("run-1", &outcome).unwrap();
        // A recording from before sessions is everyone's.
        let entry = &store.recordings("anyone").unwrap()[0];
        assert_eq!(entry.started_at, "2026-12-01 10:00:00");
        assert_eq!((entry.steps, entry.final_return), (Some(4096), Some(87.5)));
        assert_eq!(entry.outcome.as_deref(), Some("finished"));
        // So is a map from before sessions, until a session saves its own under that name.
        assert_eq!(
            store.map("anyone", "hall").unwrap().as_deref(),
            Some("S.G\n")
        );
        store.save_map("me", "hall", "S..G\n").unwrap();
        assert_eq!(store.map("me", "hall").unwrap().as_deref(), Some("S..G\n"));
        assert_eq!(
            store.maps("me").unwrap(),
            [("hall".into(), "S..G\n".into())]
        );
        assert_eq!(store.map("you", "hall").unwrap().as_deref(), Some("S.G\n"));
        drop(store);
        // Opening again applies nothing twice.
        assert_eq!(
            Store::open(dir.path())
                .unwrap()
                .recordings("anyone")
                .unwrap()
                .len(),
            1
        );
    }
}

/// A demonstration as the store keeps it: who recorded what where, and the trajectory as the
/// JSON of `labs::imitation::trajectory::Trajectory`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Demonstration {
    pub id: i64,
    pub name: String,
    pub recorded_by: String,
    pub env: String,
    pub map_name: Option<String>,
    pub map_text: Option<String>,
    pub steps: i64,
    pub episode_return: f64,
    pub saved_at: String,
    /// Shared with the class: the instructor may pool it with the others'.
    pub shared: bool,
    #[serde(skip)]
    pub trajectory: String,
}

/// What a new demonstration is: everything but its id and date.
pub struct NewDemonstration<'a> {
    pub name: &'a str,
    pub recorded_by: &'a str,
    pub env: &'a str,
    pub map_name: Option<&'a str>,
    pub map_text: Option<&'a str>,
    pub steps: usize,
    pub episode_return: f64,
    pub trajectory: &'a str,
}

pub(super) const DEMONSTRATION_COLUMNS: &str = "id, name, recorded_by, env, map_name, map_text, steps, episode_return, saved_at, trajectory, shared";

pub(super) fn demonstration_row(row: &rusqlite::Row) -> rusqlite::Result<Demonstration> {
    Ok(Demonstration {
        id: row.get(0)?,
        name: row.get(1)?,
        recorded_by: row.get(2)?,
        env: row.get(3)?,
        map_name: row.get(4)?,
        map_text: row.get(5)?,
        steps: row.get(6)?,
        episode_return: row.get(7)?,
        saved_at: row.get(8)?,
        trajectory: row.get(9)?,
        shared: row.get(10)?,
    })
}

impl Store {
    /// Saves demonstrations in one transaction, all or none; their ids, in order.
    pub fn add_demonstrations(
        &self,
        owner: &str,
        new: &[NewDemonstration],
    ) -> Result<Vec<i64>, StoreError> {
        self.in_transaction(|transaction| {
            let mut ids = Vec::with_capacity(new.len());
            for d in new {
                transaction.execute(
                    "INSERT INTO demonstrations (name, recorded_by, env, map_name, map_text, steps,
                         episode_return, trajectory, saved_at, owner)
                     VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, datetime('now'), ?9)",
                    params![
                        d.name,
                        d.recorded_by,
                        d.env,
                        d.map_name,
                        d.map_text,
                        d.steps as i64,
                        d.episode_return,
                        d.trajectory,
                        owner
                    ],
                )?;
                ids.push(transaction.last_insert_rowid());
            }
            Ok(ids)
        })
    }

    /// The demonstrations `owner` sees (its own and those from before sessions), newest first.
    pub fn demonstrations(&self, owner: &str) -> Result<Vec<Demonstration>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(&format!(
                "SELECT {DEMONSTRATION_COLUMNS} FROM demonstrations WHERE owner IN (?1, '')
                 ORDER BY id DESC"
            ))?;
            let rows = statement.query_map([owner], demonstration_row)?;
            rows.collect()
        })
    }

    pub fn demonstration(&self, id: i64, owner: &str) -> Result<Option<Demonstration>, StoreError> {
        self.with(|c| {
            c.query_row(
                &format!(
                    "SELECT {DEMONSTRATION_COLUMNS} FROM demonstrations
                     WHERE id = ?1 AND owner IN (?2, '')"
                ),
                params![id, owner],
                demonstration_row,
            )
            .optional()
        })
    }

    /// Renames `owner`'s demonstration; false when it has none with that id.
    pub fn rename_demonstration(
        &self,
        id: i64,
        owner: &str,
        name: &str,
    ) -> Result<bool, StoreError> {
        self.with(|c| {
            c.execute(
                "UPDATE demonstrations SET name = ?3 WHERE id = ?1 AND owner = ?2",
                params![id, owner, name],
            )
            .map(|changed| changed > 0)
        })
    }

    /// Shares `owner`'s demonstration with the class, or stops sharing it; false when it has
    /// none with that id.
    pub fn share_demonstration(
        &self,
        id: i64,
        owner: &str,
        shared: bool,
    ) -> Result<bool, StoreError> {
        self.with(|c| {
            c.execute(
                "UPDATE demonstrations SET shared = ?3 WHERE id = ?1 AND owner = ?2",
                params![id, owner, shared],
            )
            .map(|changed| changed > 0)
        })
    }

    /// Every demonstration shared with the class, oldest first, with its owner.
    pub fn shared_demonstrations(&self) -> Result<Vec<(Demonstration, String)>, StoreError> {
        self.with(|c| {
            let mut statement = c.prepare(&format!(
                "SELECT {DEMONSTRATION_COLUMNS}, owner FROM demonstrations WHERE shared = 1
                 ORDER BY id"
            ))?;
            let rows =
                statement.query_map([], |row| Ok((demonstration_row(row)?, row.get(11)?)))?;
            rows.collect()
        })
    }

    /// Deletes `owner`'s demonstration; false when it has none with that id.
    pub fn delete_demonstration(&self, id: i64, owner: &str) -> Result<bool, StoreError> {
        self.with(|c| {
            c.execute(
                "DELETE FROM demonstrations WHERE id = ?1 AND owner = ?2",
                params![id, owner],
            )
            .map(|changed| changed > 0)
        })
    }
}
