//! A run or a comparison as a download a student can hand in: each run's configuration, its
//! metrics as CSV, its summary, and the command line that reruns it, plus a PNG of the charts.

use crate::runs::Run;
use crate::train::{csv_header, csv_row};
use serde_json::Value;
use std::io::Write;
use std::sync::Arc;
use zip::write::SimpleFileOptions;

/// The `policylab train` command that replays a run: its starting parameters, its seed and
/// every live change it received, at the update it took effect after.
pub fn command_line(run: &Run) -> String {
    let config = &run.config;
    let mut words = vec![
        "policylab train".to_string(),
        format!("--env {}", config.request.env),
    ];
    if let Some(map) = &config.grid {
        let shipped = config
            .request
            .map
            .as_deref()
            .filter(|name| labs::env::maps::named(name).as_ref() == Some(map));
        words.push(format!("--map {}", shipped.unwrap_or("map.txt")));
    }
    words.push(format!("--algo {}", config.algorithm.name()));
    words.push(format!("--seed {}", config.request.seed));
    words.push(format!("--steps {}", config.params.get("total_steps")));
    for (name, value) in config.changed_params() {
        if name != "total_steps" {
            words.push(format!("--set {name}={value}"));
        }
    }
    for change in run.summary().changes {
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

fn metrics_csv(run: &Run) -> String {
    let mut csv = csv_header() + "\n";
    for event in run.metrics_since(0) {
        let event: Value = serde_json::from_str(&event).expect("metrics events are JSON");
        let report =
            serde_json::from_value(event["report"].clone()).expect("metrics events hold reports");
        csv.push_str(&csv_row(&report));
        csv.push('\n');
    }
    csv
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
            serde_json::to_string_pretty(&config).unwrap().as_bytes(),
        )?;
        add(
            &mut zip,
            format!("{dir}/metrics.csv"),
            metrics_csv(run).as_bytes(),
        )?;
        add(
            &mut zip,
            format!("{dir}/summary.json"),
            serde_json::to_string_pretty(&summary).unwrap().as_bytes(),
        )?;
        let command = command_line(run);
        add(
            &mut zip,
            format!("{dir}/command.txt"),
            format!("{command}\n").as_bytes(),
        )?;
        if let Some(map) = &run.config.grid {
            add(&mut zip, format!("{dir}/map.txt"), map.to_text().as_bytes())?;
        }
        readme.push_str(&format!("{dir}: {command}\n"));
    }
    if let Some(png) = charts_png {
        add(&mut zip, "charts.png".into(), png)?;
    }
    add(&mut zip, "README.txt".into(), readme.as_bytes())?;
    Ok(zip.finish().map_err(|e| e.to_string())?.into_inner())
}
