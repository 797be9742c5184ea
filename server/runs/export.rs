//! A run or a comparison as a download a student can hand in: each run's configuration, its
//! metrics as CSV (the columns its job declared), its summary, and the command line that reruns
//! it, plus a PNG of the charts.

use super::catalogue::RunConfig;
use super::{Run, RunState};
use labs::job::ScalarSpec;
use serde_json::Value;
use std::collections::BTreeMap;
use std::io::Write;
use std::sync::Arc;
use zip::write::SimpleFileOptions;

/// The CSV header: the step's index, the job's progress axis, then every declared scalar.
pub fn csv_header(progress: &str, scalars: &[ScalarSpec]) -> String {
    ["update", progress]
        .into_iter()
        .chain(scalars.iter().map(|s| s.name))
        .collect::<Vec<_>>()
        .join(",")
}

/// One CSV row; scalars that do not apply are empty cells.
pub fn csv_row(index: u64, progress: u64, values: impl Iterator<Item = Option<f64>>) -> String {
    [index.to_string(), progress.to_string()]
        .into_iter()
        .chain(values.map(|v| {
            v.map(|v| serde_json::json!(v).to_string())
                .unwrap_or_default()
        }))
        .collect::<Vec<_>>()
        .join(",")
}

/// A run's metrics events as CSV rows, by the names its job declared.
fn metrics_csv(run: &Run) -> String {
    let scalars = &run.outline.scalars;
    let mut csv = csv_header(run.outline.progress, scalars) + "\n";
    for event in run.hub().metrics() {
        let event: Value = serde_json::from_str(&event).expect("metrics events are JSON");
        let values = scalars.iter().map(|s| event["scalars"][s.name].as_f64());
        let (index, progress) = (event["index"].as_u64(), event["progress"].as_u64());
        csv.push_str(&csv_row(index.unwrap_or(0), progress.unwrap_or(0), values));
        csv.push('\n');
    }
    csv
}

/// A run's demonstrations in its bundle, as an export file.
const DEMONSTRATIONS_FILE: &str = "demonstrations.json";

/// An IRL run's changed map in its bundle, when it is not a shipped one.
const TRANSFER_MAP_FILE: &str = "transfer_map.txt";

/// The `policylab train` command that replays a run: its starting parameters, its seed and
/// every live change it received, at the update it took effect after.
pub fn command_line(config: &RunConfig, changes: &[Value]) -> String {
    let mut words = vec![
        "policylab train".to_string(),
        format!("--env {}", config.request.env),
    ];
    if config.grid.is_some() {
        words.push(format!("--map {}", config.map_name().unwrap_or("map.txt")));
    }
    words.push(format!("--algo {}", config.lab.name));
    words.push(format!("--seed {}", config.request.seed));
    if config.lab.algorithm.is_some() {
        words.push(format!("--steps {}", config.params.get("total_steps")));
    }
    if config.demonstrations.is_some() {
        words.push(format!("--demos {DEMONSTRATIONS_FILE}"));
    }
    if let Some(features) = config
        .request
        .features
        .as_deref()
        .filter(|_| config.lab.takes_features())
    {
        words.push(format!("--features {features}"));
    }
    if let Some(name) = &config.request.transfer_map {
        let shipped = labs::env::maps::named(name).is_some();
        let map = if shipped { name } else { TRANSFER_MAP_FILE };
        words.push(format!("--transfer-map {map}"));
    }
    for (name, value) in config.changed_params() {
        if name != "total_steps" {
            words.push(format!("--set {name}={value}"));
        }
    }
    for change in changes {
        words.push(format!(
            "--at {}:{}={}",
            change["update"],
            change["name"].as_str().unwrap_or_default(),
            change["value"]
        ));
    }
    words.push("--json".into());
    words.join(" ")
}

fn pretty(value: &impl serde::Serialize) -> String {
    serde_json::to_string_pretty(value).expect("summaries serialise")
}

/// Why a bundle could not be written: the server's side, never the runs'.
#[derive(Debug, thiserror::Error)]
pub enum BundleError {
    #[error("the bundle's zip: {0}")]
    Zip(#[from] zip::result::ZipError),
    #[error("the bundle: {0}")]
    Io(#[from] std::io::Error),
}

/// Adds files to a zip, whatever it is written to.
struct Zip<W: Write + std::io::Seek> {
    zip: zip::ZipWriter<W>,
}

impl<W: Write + std::io::Seek> Zip<W> {
    fn add(&mut self, name: String, bytes: &[u8]) -> Result<(), BundleError> {
        self.zip.start_file(name, SimpleFileOptions::default())?;
        Ok(self.zip.write_all(bytes)?)
    }

    /// A file copied in as it is (a recording is compressed already).
    fn copy(&mut self, name: String, from: &std::path::Path) -> Result<(), BundleError> {
        let stored = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored)
            .large_file(true);
        self.zip.start_file(name, stored)?;
        let mut file = std::fs::File::open(from)?;
        std::io::copy(&mut file, &mut self.zip)?;
        Ok(())
    }

    fn finish(self) -> Result<W, BundleError> {
        Ok(self.zip.finish()?)
    }

    /// A run's folder (see `run_folder`) under `dir`. Its command.
    fn add_run(&mut self, dir: &str, run: &Run) -> Result<String, BundleError> {
        let files = run_folder(run, None);
        for (name, text) in &files {
            self.add(format!("{dir}/{name}"), text.as_bytes())?;
        }
        Ok(files[COMMAND_FILE].trim_end().to_string())
    }
}

/// The file in a run's folder that holds the command line that reruns it.
pub const COMMAND_FILE: &str = "command.txt";

/// A run's folder, file name to text: configuration (as requested, the parameters it started
/// with and ended with, and its live changes), metrics, summary, the command that reruns it,
/// and the map, changed map and demonstrations that command needs. `ending`: how the run
/// ends, for a folder written as it ends (before its state says so).
pub fn run_folder(
    run: &Run,
    ending: Option<(RunState, Option<String>)>,
) -> BTreeMap<String, String> {
    let mut summary = run.summary();
    if let Some((state, message)) = ending {
        (summary.state, summary.message) = (state, message);
    }
    let started_with: BTreeMap<&str, f64> = run.config.params.iter().collect();
    let config = serde_json::json!({
        "request": summary.config, "started_with": started_with, "params": summary.params,
        "changes": summary.changes,
    });
    let mut files = BTreeMap::new();
    files.insert("config.json".to_string(), pretty(&config));
    files.insert("metrics.csv".to_string(), metrics_csv(run));
    files.insert("summary.json".to_string(), pretty(&summary));
    let command = command_line(&run.config, &summary.changes);
    files.insert(COMMAND_FILE.to_string(), format!("{command}\n"));
    if let Some(map) = &run.config.grid {
        files.insert("map.txt".to_string(), map.to_text());
    }
    if let Some(changed) = &run.config.transfer {
        files.insert(TRANSFER_MAP_FILE.to_string(), changed.to_text());
    }
    if let Some(demonstrations) = &run.config.demonstrations {
        files.insert(
            DEMONSTRATIONS_FILE.to_string(),
            pretty(&demonstrations.file),
        );
    }
    files
}

pub fn bundle(runs: &[Arc<Run>], charts_png: Option<&[u8]>) -> Result<Vec<u8>, BundleError> {
    let mut zip = Zip {
        zip: zip::ZipWriter::new(std::io::Cursor::new(Vec::new())),
    };
    let mut readme =
        String::from("policylab runs. Each folder reruns with the command in its command.txt.\n\n");
    for run in runs {
        let command = zip.add_run(&run.id, run)?;
        readme.push_str(&format!("{}: {command}\n", run.id));
    }
    if let Some(png) = charts_png {
        zip.add("charts.png".into(), png)?;
    }
    zip.add("README.txt".into(), readme.as_bytes())?;
    Ok(zip.finish()?.into_inner())
}

/// All of one student's work, written to `out`: every run (those still in memory whole, the
/// others as their recording's entry keeps them) with its recording, every demonstration as an
/// export file (`demonstrations`: id and file), the saved maps and the presets.
pub fn session_bundle(
    out: std::fs::File,
    owned: &crate::store::inventory::Owned,
    demonstrations: &[(i64, Value)],
    in_memory: &[Arc<Run>],
    recording_path: &dyn Fn(&str) -> std::path::PathBuf,
) -> Result<(), BundleError> {
    let mut zip = Zip {
        zip: zip::ZipWriter::new(out),
    };
    let mut readme = String::from(
        "Your policylab work. runs/ holds a folder per run (rerun it with the command in its \
         command.txt; recording.rrd opens in Rerun), demonstrations/ one export file each (import \
         it on the demonstrate page), maps/ your saved maps and presets.json your presets.\n\n",
    );
    let mut written = std::collections::HashSet::new();
    for run in in_memory {
        let command = zip.add_run(&format!("runs/{}", run.id), run)?;
        readme.push_str(&format!("runs/{}: {command}\n", run.id));
        written.insert(run.id.clone());
    }
    for entry in &owned.recordings {
        let id = &entry.entry.id;
        let dir = format!("runs/{id}");
        if !written.contains(id) {
            zip.add(format!("{dir}/entry.json"), pretty(entry).as_bytes())?;
            if let Some(command) = &entry.command {
                zip.add(
                    format!("{dir}/command.txt"),
                    format!("{command}\n").as_bytes(),
                )?;
                readme.push_str(&format!("{dir}: {command}\n"));
            }
        }
        let recording = recording_path(id);
        if recording.exists() {
            zip.copy(format!("{dir}/recording.rrd"), &recording)?;
        }
    }
    for (id, file) in demonstrations {
        zip.add(format!("demonstrations/{id}.json"), pretty(file).as_bytes())?;
    }
    for (name, text) in &owned.maps {
        zip.add(format!("maps/{name}.txt"), text.as_bytes())?;
    }
    let presets: Vec<Value> = owned
        .presets
        .iter()
        .map(|(lab, name, query)| serde_json::json!({ "lab": lab, "name": name, "query": query }))
        .collect();
    zip.add("presets.json".into(), pretty(&presets).as_bytes())?;
    zip.add("README.txt".into(), readme.as_bytes())?;
    zip.finish().map(|_| ())
}
