//! `policylab train`: a lab headless. Policy-gradient runs print one JSON line per update and a
//! summary, and `--seeds A-B` runs seeds on parallel threads and summarises across them; any
//! other lab's job (value iteration) prints one JSON line per step and how it ended.

use super::CliError;
use crate::error::FieldError;
use crate::recording::{Recorder, RunDescription, Sinks};
use crate::runs::catalogue::{RunConfig, RunRequest};
use crate::runs::export::{csv_header, csv_row};
use crate::runs::headless::{
    ParamChange, RunPlan, SeedSummary, parse_change, quartiles, run_job, run_seed,
};
use crate::runs::registry::{self, Environment, RunKind};
use labs::job::JobOutline;
use labs::job::{StepReport, named_scalars};
use labs::params::ParamValues;
use labs::pg::job::step_report;
use labs::pg::schema::Algorithm;
use labs::pg::trainer::UpdateReport;
use serde_json::{Value, json};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct TrainArgs {
    /// `cartpole` or `gridworld`.
    #[arg(long, default_value = "cartpole")]
    pub env: String,
    /// Gridworld only: a shipped map name or a map file.
    #[arg(long)]
    pub map: Option<String>,
    /// The kind of run: a policy-gradient algorithm, value iteration, or an imitation or
    /// inverse-RL lab.
    #[arg(long, default_value = "ppo-clip", value_parser = run_kinds())]
    pub algo: String,
    /// A parameter as name=value (repeatable); `policylab train --algo A --list` shows them.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Change a live parameter after UPDATE updates, as `UPDATE:NAME=VALUE` (repeatable): the
    /// changes a lab page made, replayed.
    #[arg(long = "at", value_name = "UPDATE:NAME=VALUE")]
    pub at: Vec<String>,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// A range of seeds, as 0-7, trained on parallel threads and summarised.
    #[arg(long)]
    pub seeds: Option<String>,
    /// Environment steps to train for (default: the lab's total_steps, 100k on CartPole and
    /// 300k on a gridworld).
    #[arg(long)]
    pub steps: Option<u64>,
    /// One JSON line per update and a JSON summary, no progress bar.
    #[arg(long)]
    pub json: bool,
    /// Write each seed's metrics as CSV into this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Record the run to this .rrd file (one seed only).
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// With --record: also stream to a Rerun viewer or proxy at this address.
    #[arg(long, value_name = "rerun+http://HOST:PORT/proxy")]
    pub rerun_url: Option<String>,
    /// irl: the state features the reward is linear in: onehot, coords or celltype, or several
    /// joined by commas.
    #[arg(long, default_value = "onehot")]
    pub features: String,
    /// irl: a changed map (name or file) to take the recovered reward to at the end.
    #[arg(long)]
    pub transfer_map: Option<String>,
    /// bc, irl: learn from this demonstrations file (as the lab exports it, or as a bundle holds it)
    /// instead of the scripted expert.
    #[arg(long)]
    pub demos: Option<String>,
    /// Print the algorithm's parameters (name, default, range, meaning) and exit.
    #[arg(long)]
    pub list: bool,
    /// CartPole: end each seed once it is solved (as `bench` does) instead of using all its steps.
    #[arg(long)]
    pub until_solved: bool,
}

/// Every kind of run the registry declares, as `--algo`'s values.
fn run_kinds() -> clap::builder::PossibleValuesParser {
    clap::builder::PossibleValuesParser::new(registry::run_kinds().map(|kind| kind.name))
}

/// The lab's parameters: the schema's defaults, `--steps` where the lab has a step budget,
/// then every `--set`.
pub fn build_params(
    lab: &RunKind,
    env: Environment,
    assignments: &[String],
    steps: Option<u64>,
) -> Result<ParamValues, CliError> {
    let mut params = lab.default_params(env);
    if let Some(steps) = steps.filter(|_| params.find("total_steps").is_some()) {
        params
            .set("total_steps", steps as f64)
            .map_err(|e| format!("--steps: {e}"))?;
    }
    let snake_case: Vec<String> = assignments.iter().map(|a| snake_case_name(a)).collect();
    let mut given = Vec::new();
    for (assignment, written) in snake_case.iter().zip(assignments) {
        let (name, value) = labs::params::parse_assignment(assignment)
            .map_err(|e| format!("--set {written}: {e}"))?;
        given.push((name, value));
    }
    params
        .set_all(given)
        .map_err(|(name, _, e)| format!("--set {name}: {e}"))?;
    Ok(params)
}

/// A kebab-case name (`clip-eps=0.1`) is the schema's snake_case one; the value stays as written.
fn snake_case_name(assignment: &str) -> String {
    match assignment.split_once('=') {
        Some((name, value)) => format!("{}={value}", name.replace('-', "_")),
        None => assignment.to_string(),
    }
}

fn build_config(args: &TrainArgs) -> Result<RunConfig, CliError> {
    let kind = registry::run_kind(&args.algo).map_err(|e| format!("--algo: {e}"))?;
    let env = Environment::parse(&args.env).map_err(|e| format!("--env: {e}"))?;
    let demonstrations = args
        .demos
        .as_deref()
        .map(|path| {
            let on_gridworld = env == Environment::Gridworld;
            super::imitation::read_demonstrations(path, on_gridworld, args.map.is_some())
        })
        .transpose()?;
    // Without --map, a gridworld is the one the demonstrations were recorded on.
    let recorded_on = demonstrations
        .as_ref()
        .and_then(|d| d.map_text.clone())
        .filter(|_| args.map.is_none());
    let params = build_params(kind, env, &args.set, args.steps)?;
    let request = RunRequest {
        env: args.env.clone(),
        map: args.map.clone(),
        map_text: recorded_on,
        algo: args.algo.clone(),
        params: params.iter().map(|(n, v)| (n.to_string(), v)).collect(),
        seed: args.seed,
        demonstrations: None,
        features: kind.takes_features().then(|| args.features.clone()),
        transfer_map: args.transfer_map.clone(),
        train_delay_ms: None,
    };
    let map_file =
        |path: &str| std::fs::read_to_string(path).map_err(|e| format!("a readable file: {e}"));
    let mut config = request.validate(&map_file).map_err(flag_error)?;
    if let Some(demonstrations) = demonstrations {
        config
            .learn_from(demonstrations)
            .map_err(|e| format!("--demos: {}", e.error))?;
    }
    Ok(config)
}

/// A request's error, named by the flag that set its field.
fn flag_error(error: FieldError) -> String {
    let flag = match error.field.as_str() {
        "map_text" => "--demos: its map".to_string(),
        field if field.starts_with("params") => "--set".to_string(),
        field => format!("--{}", field.replace('_', "-")),
    };
    format!("{flag}: {}", error.error)
}

pub fn parse_seeds(text: &str) -> Result<Vec<u64>, CliError> {
    let bad = || format!("--seeds: '{text}' is not a seed range like 0-7");
    let (start, end) = text.split_once('-').ok_or_else(bad)?;
    let (start, end): (u64, u64) = (
        start.trim().parse().map_err(|_| bad())?,
        end.trim().parse().map_err(|_| bad())?,
    );
    if end < start || end - start >= 256 {
        return Err(format!("--seeds: '{text}' must go upwards and name at most 256 seeds").into());
    }
    Ok((start..=end).collect())
}

pub fn run(args: &TrainArgs) -> Result<(), CliError> {
    if args.list {
        let lab = registry::run_kind(&args.algo).map_err(|e| format!("--algo: {e}"))?;
        let env = Environment::parse(&args.env).map_err(|e| format!("--env: {e}"))?;
        let schema = serde_json::to_string_pretty(&lab.schema(env)).expect("schemas serialise");
        println!("{schema}");
        return Ok(());
    }
    let config = build_config(args)?;
    let changes: Vec<ParamChange> = args
        .at
        .iter()
        .map(|c| parse_change(c))
        .collect::<Result<_, _>>()?;
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).map_err(|e| format!("--out {}: {e}", dir.display()))?;
    }
    match config.lab.algorithm {
        Some(algorithm) => train_seeds(&config, algorithm, &changes, args),
        None => run_lab_job(&config, &changes, args),
    }
}

/// A CSV file of metrics in `--out`, with the header of the job's declared scalars.
fn open_csv(args: &TrainArgs, name: &str, outline: &JobOutline) -> Result<Option<Csv>, CliError> {
    let Some(dir) = &args.out else {
        return Ok(None);
    };
    let path = dir.join(name);
    let mut file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    writeln!(file, "{}", csv_header(outline.progress, &outline.scalars))
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(Some(Csv {
        file,
        path,
        failed: None,
    }))
}

/// A metrics file being written; the first write error is kept and reported at the end.
struct Csv {
    file: std::fs::File,
    path: PathBuf,
    failed: Option<String>,
}

impl Csv {
    fn write(&mut self, index: u64, step: &StepReport) {
        let row = csv_row(index, step.progress, step.scalars.iter().copied());
        if let Err(e) = writeln!(self.file, "{row}") {
            self.failed
                .get_or_insert(format!("{}: {e}", self.path.display()));
        }
    }

    fn finish(self) -> Result<(), CliError> {
        self.failed.map_or(Ok(()), |why| Err(CliError::Failed(why)))
    }
}

/// The recording of a headless run: the same entities as the lab's, to a file and, if asked,
/// to a viewer.
fn start_recording(
    args: &TrainArgs,
    config: &RunConfig,
    outline: &JobOutline,
) -> Result<Option<Recorder>, CliError> {
    let Some(path) = &args.record else {
        return Ok(None);
    };
    let started = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let id = format!("train-{started:x}-seed{}", config.request.seed);
    let recorded = json!({ "env": args.env, "map": args.map, "algo": config.lab.name, "seed": config.request.seed, "params": config.request.params, "at": args.at });
    let sinks = Sinks {
        path,
        proxy_url: args.rerun_url.as_deref(),
    };
    let description = RunDescription {
        id: &id,
        name: &config.title(),
        config: &recorded,
        outline,
        grid: config.grid.as_ref(),
    };
    Recorder::start(sinks, &description)
        .map(Some)
        .map_err(|e| CliError::Failed(format!("--record: {e}")))
}

fn log_changes(recorder: &Recorder, changes: &[ParamChange]) {
    for change in changes {
        let text = format!(
            "{} = {} from update {}",
            change.name,
            change.value,
            change.after_update + 1
        );
        recorder.log_text(change.after_update, &text);
    }
}

/// Any lab's job, driven to its end: one JSON line per step, then how it ended.
fn run_lab_job(
    config: &RunConfig,
    changes: &[ParamChange],
    args: &TrainArgs,
) -> Result<(), CliError> {
    let job = config.job()?;
    let outline = JobOutline::of(job.as_ref());
    let mut csv = open_csv(args, "metrics.csv", &outline)?;
    let recorder = start_recording(args, config, &outline)?;
    let (mut steps, mut ended) = (0, None);
    run_job(job, changes, &mut |index, step| {
        if let Some(recorder) = &recorder {
            recorder.log_step(index, step, &outline.scalars);
        }
        if let Some(csv) = csv.as_mut() {
            csv.write(index, step);
        }
        if args.json {
            let scalars: serde_json::Map<String, Value> =
                named_scalars(&outline.scalars, &step.scalars)
                    .map(|(name, value)| (name.to_string(), json!(value)))
                    .collect();
            println!(
                "{}",
                json!({ "update": index, outline.progress: step.progress, "scalars": scalars, "report": step.detail })
            );
        }
        steps = index;
        ended.clone_from(&step.ended);
    })?;
    if let Some(recorder) = recorder {
        log_changes(&recorder, changes);
        recorder.finish();
    }
    csv.map_or(Ok(()), Csv::finish)?;
    let summary = json!({ "summary": { "env": args.env, "algo": config.lab.name, "params": config.request.params, "steps": steps, "ended": ended } });
    print_summary(&summary, args.json);
    Ok(())
}

fn train_seeds(
    config: &RunConfig,
    algorithm: Algorithm,
    changes: &[ParamChange],
    args: &TrainArgs,
) -> Result<(), CliError> {
    let seeds = match &args.seeds {
        Some(range) => parse_seeds(range)?,
        None => vec![args.seed],
    };
    if args.record.is_some() && seeds.len() > 1 {
        return Err("--record takes one seed: record seeds one run at a time".into());
    }
    let show_progress = !args.json && seeds.len() == 1 && std::io::stderr().is_terminal();
    let results: Vec<Result<SeedSummary, CliError>> = std::thread::scope(|scope| {
        let handles: Vec<_> = seeds
            .iter()
            .map(|&seed| {
                let mut config = config.clone();
                config.request.seed = seed;
                scope.spawn(move || train_seed(&config, algorithm, changes, args, show_progress))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err("a training thread panicked".into()))
            })
            .collect()
    });
    let summaries: Vec<SeedSummary> = results.into_iter().collect::<Result<_, _>>()?;
    let summary = json!({
        "summary": {
            "env": args.env,
            "algo": algorithm.name(),
            "params": config.request.params,
            "seeds": summaries,
            "steps_to_solve": quartiles(summaries.iter().map(|s| s.steps_to_solve.map(|v| v as f64))),
            "seconds_to_solve": quartiles(summaries.iter().map(|s| s.seconds_to_solve)),
        }
    });
    print_summary(&summary, args.json);
    Ok(())
}

/// The closing summary: one line with `--json`, indented otherwise.
fn print_summary(summary: &Value, json_lines: bool) {
    if json_lines {
        println!("{summary}");
    } else {
        println!(
            "{}",
            serde_json::to_string_pretty(summary).expect("summaries serialise")
        );
    }
}

fn report_line(report: &UpdateReport, seed: u64, seconds: f64) -> String {
    let mut line = serde_json::to_value(report).expect("reports serialise");
    line["seed"] = json!(seed);
    line["wall_seconds"] = json!(seconds);
    line.to_string()
}

fn train_seed(
    config: &RunConfig,
    algorithm: Algorithm,
    changes: &[ParamChange],
    args: &TrainArgs,
    progress: bool,
) -> Result<SeedSummary, CliError> {
    let seed = config.request.seed;
    let outline = JobOutline::of(config.job()?.as_ref());
    let mut csv = open_csv(args, &format!("metrics_seed{seed}.csv"), &outline)?;
    let recorder = start_recording(args, config, &outline)?;
    let total_steps = config.params.get("total_steps");
    let mut on_update = |report: &UpdateReport, seconds: f64| {
        if recorder.is_some() || csv.is_some() {
            let step = step_report(algorithm, report, total_steps);
            if let Some(recorder) = &recorder {
                recorder.log_step(report.update, &step, &outline.scalars);
            }
            if let Some(csv) = csv.as_mut() {
                csv.write(report.update, &step);
            }
        }
        if args.json {
            println!("{}", report_line(report, seed, seconds));
        }
        if progress {
            let done = report.env_steps as f64 / total_steps;
            let bar = "#".repeat((done * 30.0) as usize);
            eprint!(
                "\r[{bar:<30}] {:>8} steps  return {:>7.1}",
                report.env_steps,
                report.mean_return.unwrap_or(0.0)
            );
        }
    };
    let plan = RunPlan {
        max_steps: total_steps as u64,
        stop_when_solved: args.until_solved,
        on_update: &mut on_update,
        changes,
    };
    let summary = run_seed(config.grid.as_ref(), algorithm, &config.params, seed, plan)?;
    if let Some(recorder) = recorder {
        log_changes(&recorder, changes);
        recorder.finish();
    }
    if progress {
        eprintln!();
    }
    csv.map_or(Ok(()), Csv::finish)?;
    Ok(summary)
}
