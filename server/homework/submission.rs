//! A submission: what a student working on their own machine hands in (every ended run's
//! folder, their demonstrations and DAgger sessions as export files, their answers, and the
//! machine it was made on), and its verification on the instructor's machine: every run is
//! rerun from its recorded command and seed, and its metrics must match the ones handed in.

use super::Homework;
use super::TaskState;
use super::evidence::{Evidence, RunResult, parse_metrics};
use crate::runs::export::COMMAND_FILE;
use crate::store::homework::{DaggerFacts, DemonstrationFacts};
use labs::env::gridworld::{Features, GridMap, Gridworld};
use labs::imitation::trajectory::{Trajectory, validate};
use serde::Serialize;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::path::Path;

/// The file of a submission that says whose it is and where it was made.
const HOMEWORK_FILE: &str = "homework.json";

/// Metrics that reproduce agree to this share of their size (the same binary on the same
/// processor kind gives the same bits; the CSV's decimal text is exact for f64).
const SAME_METRIC: f64 = 1e-9;

#[derive(Debug, Clone, Default)]
pub struct Submission {
    pub student: String,
    /// The processor it was made on and the instruction set of each kernel.
    pub made_on: Value,
    /// Each run's folder: id, then file name to text.
    pub runs: BTreeMap<String, BTreeMap<String, String>>,
    /// Each demonstration's export file, by id.
    pub demonstrations: BTreeMap<i64, Value>,
    /// Each DAgger session's export file, by id.
    pub dagger: BTreeMap<i64, Value>,
    pub answers: BTreeMap<String, f64>,
}

/// This machine, as a submission or a verification names it.
pub fn this_machine() -> Value {
    json!(labs::kernels::this_machine())
}

impl Submission {
    /// The zip a student downloads; `tasks` is the state their own server gave each task, for
    /// them to read (the instructor's server grades again).
    pub fn to_zip(&self, tasks: &[TaskState]) -> Result<Vec<u8>, String> {
        let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        let mut add = |name: String, text: &str| -> Result<(), String> {
            zip.start_file(name, zip::write::SimpleFileOptions::default())
                .map_err(|e| e.to_string())?;
            zip.write_all(text.as_bytes()).map_err(|e| e.to_string())
        };
        let pretty = |value: &Value| serde_json::to_string_pretty(value).expect("JSON serialises");
        let homework = json!({
            "student": self.student, "made_on": self.made_on, "answers": self.answers,
            "tasks": tasks,
        });
        add(HOMEWORK_FILE.into(), &pretty(&homework))?;
        for (id, files) in &self.runs {
            for (name, text) in files {
                add(format!("runs/{id}/{name}"), text)?;
            }
        }
        for (id, file) in &self.demonstrations {
            add(format!("demonstrations/{id}.json"), &pretty(file))?;
        }
        for (id, file) in &self.dagger {
            add(format!("dagger/{id}.json"), &pretty(file))?;
        }
        let done = zip.finish().map_err(|e| e.to_string())?;
        Ok(done.into_inner())
    }

    /// A submission's zip read back, or what in it is not a submission.
    pub fn from_zip(bytes: &[u8]) -> Result<Submission, String> {
        let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes))
            .map_err(|e| format!("not a zip: {e}"))?;
        let mut submission = Submission::default();
        let mut homework = None;
        for index in 0..archive.len() {
            let mut entry = archive.by_index(index).map_err(|e| e.to_string())?;
            let name = entry.name().map_err(|e| e.to_string())?.to_string();
            let mut text = String::new();
            entry
                .read_to_string(&mut text)
                .map_err(|e| format!("{name}: {e}"))?;
            let json = |text: &str| -> Result<Value, String> {
                serde_json::from_str(text).map_err(|e| format!("{name} is not JSON: {e}"))
            };
            let parts: Vec<&str> = name.split('/').collect();
            match parts.as_slice() {
                [HOMEWORK_FILE] => homework = Some(json(&text)?),
                ["runs", id, file] => {
                    let folder = submission.runs.entry(id.to_string()).or_default();
                    folder.insert(file.to_string(), text);
                }
                ["demonstrations", file] | ["dagger", file] => {
                    let id = file
                        .strip_suffix(".json")
                        .and_then(|id| id.parse::<i64>().ok())
                        .ok_or_else(|| format!("{name}: not an id's .json file"))?;
                    let into = match parts[0] {
                        "dagger" => &mut submission.dagger,
                        _ => &mut submission.demonstrations,
                    };
                    into.insert(id, json(&text)?);
                }
                _ => return Err(format!("{name}: a submission holds no such file")),
            }
        }
        let homework = homework.ok_or_else(|| format!("{HOMEWORK_FILE} is missing"))?;
        submission.student = homework["student"]
            .as_str()
            .filter(|name| !name.trim().is_empty())
            .ok_or_else(|| format!("{HOMEWORK_FILE} names no student"))?
            .to_string();
        submission.made_on = homework["made_on"].clone();
        submission.answers = serde_json::from_value(homework["answers"].clone())
            .map_err(|e| format!("{HOMEWORK_FILE}'s answers: {e}"))?;
        Ok(submission)
    }
}

/// What rerunning one run showed.
#[derive(Debug, Clone, Serialize)]
pub struct RunCheck {
    pub id: String,
    pub reproduced: bool,
    pub note: String,
}

/// A submission checked on the instructor's machine, and each task graded on what held.
#[derive(Debug, Clone, Serialize)]
pub struct Verification {
    pub student: String,
    pub verified: bool,
    /// Why not, naming the run or item.
    pub refused: Vec<String>,
    pub made_on: Value,
    pub rerun_on: Value,
    /// The runs were rerun on a different processor kind: their metrics are the rerun's, not
    /// compared with the student's.
    pub judged_on_rerun: bool,
    pub runs: Vec<RunCheck>,
    pub tasks: Vec<TaskState>,
    pub points: u32,
    pub total: u32,
}

/// Rebuilds the evidence of `submission` on this machine and grades it: runs that reproduce
/// (or, on another processor kind, their reruns), demonstrations that replay on their map,
/// and the answers. `policylab` is the binary that reruns the runs.
pub fn verify(submission: &Submission, homework: &Homework, policylab: &Path) -> Verification {
    let rerun_on = this_machine();
    let same_kind = submission.made_on["kernels"] == rerun_on["kernels"];
    let mut refused = Vec::new();
    let mut evidence = Evidence {
        answers: submission.answers.clone(),
        ..Evidence::default()
    };
    let mut runs = Vec::new();
    for (id, files) in &submission.runs {
        let outcome = rerun(files, policylab).and_then(|rerun_csv| {
            let handed_in = RunResult::from_folder(id, files)?;
            compare(&handed_in, &rerun_csv, same_kind)?;
            let mut judged = files.clone();
            judged.insert("metrics.csv".into(), rerun_csv);
            RunResult::from_folder(id, &judged)
        });
        match outcome {
            Ok(run) => {
                let note = match same_kind {
                    true => "reran to the same metrics".to_string(),
                    false => "rerun on the instructor's machine, judged on the rerun".to_string(),
                };
                evidence.runs.push(run);
                runs.push(RunCheck {
                    id: id.clone(),
                    reproduced: true,
                    note,
                });
            }
            Err(why) => {
                refused.push(format!("run {id} does not reproduce: {why}"));
                runs.push(RunCheck {
                    id: id.clone(),
                    reproduced: false,
                    note: why,
                });
            }
        }
    }
    for (&id, file) in &submission.demonstrations {
        match demonstration_facts(id, file) {
            Ok(facts) => evidence.demonstrations.extend(facts),
            Err(why) => refused.push(format!("demonstration {id}: {why}")),
        }
    }
    for (&id, file) in &submission.dagger {
        match dagger_facts(id, file) {
            Ok(facts) => evidence.dagger.push(facts),
            Err(why) => refused.push(format!("DAgger session {id}: {why}")),
        }
    }
    let tasks = homework.grade(&evidence);
    Verification {
        student: submission.student.clone(),
        verified: refused.is_empty(),
        refused,
        made_on: submission.made_on.clone(),
        rerun_on,
        judged_on_rerun: !same_kind,
        runs,
        points: tasks.iter().map(TaskState::earned).sum(),
        total: homework.assignment.total_points(),
        tasks,
    }
}

/// The flags a recorded command may carry, each with whether it takes a value. A file a flag
/// names must be one of the run's own folder.
const RERUN_FLAGS: [(&str, bool); 11] = [
    ("--env", true),
    ("--map", true),
    ("--algo", true),
    ("--seed", true),
    ("--steps", true),
    ("--demos", true),
    ("--features", true),
    ("--transfer-map", true),
    ("--set", true),
    ("--at", true),
    ("--json", false),
];

/// The arguments of a recorded `policylab train` command, or why it is not one to run.
fn rerun_arguments(command: &str) -> Result<Vec<String>, String> {
    let words: Vec<&str> = command.split_whitespace().collect();
    let ["policylab", "train", flags @ ..] = words.as_slice() else {
        return Err(format!("{COMMAND_FILE} is not a policylab train command"));
    };
    let mut arguments = vec!["train".to_string()];
    let mut rest = flags.iter();
    while let Some(&flag) = rest.next() {
        let takes_value = RERUN_FLAGS
            .iter()
            .find(|(name, _)| *name == flag)
            .map(|&(_, takes)| takes)
            .ok_or_else(|| {
                format!("{COMMAND_FILE} has the flag {flag}, which a run never records")
            })?;
        arguments.push(flag.to_string());
        if takes_value {
            let value = rest
                .next()
                .ok_or_else(|| format!("{COMMAND_FILE}: {flag} has no value"))?;
            if value.contains('/') || value.contains('\\') {
                return Err(format!(
                    "{COMMAND_FILE}: {flag} {value} is outside the run's folder"
                ));
            }
            arguments.push(value.to_string());
        }
    }
    Ok(arguments)
}

/// Reruns a run's command in a folder of its own files: the metrics CSV it writes.
fn rerun(files: &BTreeMap<String, String>, policylab: &Path) -> Result<String, String> {
    let command = files
        .get(COMMAND_FILE)
        .ok_or_else(|| format!("{COMMAND_FILE} is missing"))?;
    let arguments = rerun_arguments(command)?;
    let folder = std::env::temp_dir().join(format!("policylab-verify-{}", crate::random_id()));
    let out = folder.join("out");
    let result = (|| {
        std::fs::create_dir_all(&out)
            .map_err(|e| format!("cannot make a folder to rerun in: {e}"))?;
        for (name, text) in files {
            if name.contains('/') || name.contains('\\') || name == ".." {
                return Err(format!("the file name {name} is not of a run's folder"));
            }
            std::fs::write(folder.join(name), text).map_err(|e| format!("{name}: {e}"))?;
        }
        let ran = std::process::Command::new(policylab)
            .args(&arguments)
            .arg("--out")
            .arg(&out)
            .current_dir(&folder)
            .stdout(std::process::Stdio::null())
            .output()
            .map_err(|e| format!("cannot start {}: {e}", policylab.display()))?;
        if !ran.status.success() {
            let said = String::from_utf8_lossy(&ran.stderr);
            return Err(format!("its command failed: {}", said.trim()));
        }
        let seed_file = out.join(format!("metrics_seed{}.csv", seed_of(&arguments)));
        let written = if seed_file.exists() {
            seed_file
        } else {
            out.join("metrics.csv")
        };
        std::fs::read_to_string(&written).map_err(|e| format!("its rerun wrote no metrics: {e}"))
    })();
    let _ = std::fs::remove_dir_all(&folder);
    result
}

fn seed_of(arguments: &[String]) -> String {
    arguments
        .iter()
        .position(|a| a == "--seed")
        .and_then(|at| arguments.get(at + 1))
        .cloned()
        .unwrap_or_else(|| "0".into())
}

/// The handed-in metrics against the rerun's: every update the run reported must be the
/// rerun's (a stopped run's are its first ones), and a finished run must have all of them.
fn compare(handed_in: &RunResult, rerun_csv: &str, same_kind: bool) -> Result<(), String> {
    let rerun = parse_metrics(rerun_csv).map_err(|e| format!("its rerun's {e}"))?;
    if handed_in.state == "finished" && handed_in.rows.len() != rerun.len() {
        return Err(format!(
            "it finished after {} updates, and reruns to {}",
            handed_in.rows.len(),
            rerun.len()
        ));
    }
    if handed_in.rows.len() > rerun.len() {
        return Err(format!(
            "it has {} updates, more than its rerun's {}",
            handed_in.rows.len(),
            rerun.len()
        ));
    }
    if !same_kind {
        return Ok(());
    }
    for (given, again) in handed_in.rows.iter().zip(&rerun) {
        let update = given.update;
        if (given.update, given.progress) != (again.update, again.progress) {
            return Err(format!(
                "update {update} is not the rerun's update {}",
                again.update
            ));
        }
        for (name, value) in &given.scalars {
            let rerun_value = again.scalars.get(name);
            let agrees = rerun_value.is_some_and(|v| {
                (v - value).abs() <= SAME_METRIC * v.abs().max(value.abs()).max(1e-300)
            });
            if !agrees {
                let found = rerun_value.map_or("nothing".to_string(), f64::to_string);
                return Err(format!(
                    "{name} at update {update} is {value}, and the rerun gives {found}"
                ));
            }
        }
        if let Some(name) = again
            .scalars
            .keys()
            .find(|name| !given.scalars.contains_key(*name))
        {
            return Err(format!("{name} at update {update} is missing"));
        }
    }
    Ok(())
}

/// The demonstrations of an export file, each replayed on its environment.
fn demonstration_facts(id: i64, file: &Value) -> Result<Vec<DemonstrationFacts>, String> {
    let env = file["env"].as_str().ok_or("the file names no env")?;
    let map_name = file["map"].as_str().map(str::to_string);
    let trajectories = file["trajectories"]
        .as_array()
        .ok_or("the file has no trajectories")?;
    let gridworld = match env {
        "gridworld" => {
            let map = match (&map_name, file["map_text"].as_str()) {
                (_, Some(text)) => GridMap::parse(text).map_err(|e| format!("its map: {e}"))?,
                (Some(name), None) => labs::env::maps::named(name)
                    .ok_or_else(|| format!("its map {name} is not a shipped one"))?,
                (None, None) => return Err("the file has no map".into()),
            };
            Some(Gridworld::new(map, Features::OneHot))
        }
        "cartpole" => None,
        other => return Err(format!("{other} is not an environment")),
    };
    let mut facts = Vec::new();
    for (index, named) in trajectories.iter().enumerate() {
        let trajectory: Trajectory = serde_json::from_value(named.clone())
            .map_err(|e| format!("trajectory {index}: {e}"))?;
        let replayed = match &gridworld {
            Some(world) => validate(&trajectory, world),
            None => validate(&trajectory, &labs::env::cartpole::CartPole::default()),
        };
        replayed.map_err(|e| {
            format!(
                "trajectory {index} does not replay on its map: {}: {}",
                e.field, e.reason
            )
        })?;
        facts.push(DemonstrationFacts {
            id,
            name: named["name"]
                .as_str()
                .unwrap_or("demonstration")
                .to_string(),
            env: env.to_string(),
            map_name: map_name.clone(),
            episode_return: trajectory.episode_return(),
        });
    }
    Ok(facts)
}

/// A DAgger session's export: its rounds labelled after the first, each label an action.
fn dagger_facts(id: i64, file: &Value) -> Result<DaggerFacts, String> {
    let rounds = file["rounds"].as_array().ok_or("the file has no rounds")?;
    let unlabelled = rounds.iter().any(|round| {
        round["labels"].as_array().is_none_or(|labels| {
            labels
                .iter()
                .any(|label| label["action"].as_u64().is_none())
        })
    });
    if unlabelled {
        return Err("a round of it has a state without an action".into());
    }
    Ok(DaggerFacts {
        id,
        env: file["env"]
            .as_str()
            .ok_or("the file names no env")?
            .to_string(),
        map_name: file["map"].as_str().map(str::to_string),
        finished_rounds: rounds.len() + 1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_recorded_command_runs_only_train_with_the_flags_a_run_records_and_its_own_files() {
        assert_eq!(
            rerun_arguments(
                "policylab train --env gridworld --map map.txt --algo bc --seed 3 --json"
            )
            .unwrap(),
            [
                "train",
                "--env",
                "gridworld",
                "--map",
                "map.txt",
                "--algo",
                "bc",
                "--seed",
                "3",
                "--json"
            ]
        );
        assert!(rerun_arguments("policylab serve --port 80").is_err());
        assert!(
            rerun_arguments("policylab train --algo bc --record /tmp/x.rrd")
                .unwrap_err()
                .contains("--record")
        );
        assert!(
            rerun_arguments("policylab train --map ../../etc/passwd")
                .unwrap_err()
                .contains("outside the run's folder")
        );
    }
}
