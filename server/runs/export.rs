//! A run or a comparison as a download a student can hand in: each run's configuration, its
//! metrics as CSV (the columns its job declared), its summary, and the command line that reruns
//! it, plus a PNG of the charts.

use super::Run;
use super::catalogue::{Lab, RunConfig};
use labs::job::ScalarSpec;
use serde_json::Value;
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
    words.push(format!("--algo {}", config.lab.name()));
    words.push(format!("--seed {}", config.request.seed));
    if matches!(config.lab, Lab::PolicyGradient(_)) {
        words.push(format!("--steps {}", config.params.get("total_steps")));
    }
    if config.demonstrations.is_some() {
        words.push(format!("--demos {DEMONSTRATIONS_FILE}"));
    }
    if let Some(features) = config
        .request
        .features
        .as_deref()
        .filter(|_| matches!(config.lab, Lab::Irl | Lab::Apprenticeship))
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

pub fn bundle(runs: &[Arc<Run>], charts_png: Option<&[u8]>) -> Result<Vec<u8>, String> {
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = SimpleFileOptions::default();
    let add = |zip: &mut zip::ZipWriter<_>, name: String, bytes: &[u8]| -> Result<(), String> {
        zip.start_file(name, options).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())
    };
    let mut readme =
        String::from("policylab runs. Each folder reruns with the command in its command.txt.\n\n");
    for run in runs {
        let summary = run.summary();
        let dir = &run.id;
        let config = serde_json::json!({ "request": summary.config, "params": summary.params, "changes": summary.changes });
        add(
            &mut zip,
            format!("{dir}/config.json"),
            pretty(&config).as_bytes(),
        )?;
        add(
            &mut zip,
            format!("{dir}/metrics.csv"),
            metrics_csv(run).as_bytes(),
        )?;
        add(
            &mut zip,
            format!("{dir}/summary.json"),
            pretty(&summary).as_bytes(),
        )?;
        let command = command_line(&run.config, &summary.changes);
        add(
            &mut zip,
            format!("{dir}/command.txt"),
            format!("{command}\n").as_bytes(),
        )?;
        if let Some(map) = &run.config.grid {
            add(&mut zip, format!("{dir}/map.txt"), map.to_text().as_bytes())?;
        }
        if let Some(changed) = &run.config.transfer {
            let file = format!("{dir}/{TRANSFER_MAP_FILE}");
            add(&mut zip, file, changed.to_text().as_bytes())?;
        }
        if let Some(demonstrations) = &run.config.demonstrations {
            let file = pretty(&demonstrations.file);
            add(
                &mut zip,
                format!("{dir}/{DEMONSTRATIONS_FILE}"),
                file.as_bytes(),
            )?;
        }
        readme.push_str(&format!("{dir}: {command}\n"));
    }
    if let Some(png) = charts_png {
        add(&mut zip, "charts.png".into(), png)?;
    }
    add(&mut zip, "README.txt".into(), readme.as_bytes())?;
    Ok(zip.finish().map_err(|e| e.to_string())?.into_inner())
}
