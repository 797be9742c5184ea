//! `policylab train`: headless policy-gradient runs, one JSON line per update, a summary at
//! the end; `--seeds A-B` runs seeds on parallel threads and summarises across them.

use crate::cli::TrainArgs;
use crate::simulate::load_map;
use labs::env::Env;
use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, Gridworld};
use labs::params::ParamValues;
use labs::pg::schema::Algorithm;
use labs::pg::trainer::{PolicyGradient, SCALAR_NAMES, UpdateReport};
use labs::tabular::policy_evaluation::evaluate;
use labs::tabular::value_iteration::value_iteration;
use serde::Serialize;
use serde_json::{Value, json};
use std::io::{IsTerminal, Write};
use std::time::Instant;

/// CartPole-v1 counts as solved at this mean return (of the last 20 episodes, then of a
/// 20-episode greedy evaluation).
pub const CARTPOLE_SOLVED: f64 = 475.0;
const EVAL_EPISODES: usize = 20;

/// How one seed's run ended.
#[derive(Debug, Clone, Serialize)]
pub struct SeedSummary {
    pub seed: u64,
    pub env_steps: u64,
    pub seconds: f64,
    pub steps_to_solve: Option<u64>,
    pub seconds_to_solve: Option<f64>,
    /// Mean greedy-policy return over 20 fresh episodes (CartPole).
    pub eval_return: Option<f64>,
    /// Gridworld: the exact value of the final policy and of an optimal one, from the start
    /// distribution.
    pub exact_value: Option<f64>,
    pub optimal_value: Option<f64>,
}

/// The environment of a run, as the command line names it.
#[derive(Clone)]
pub enum LabEnv {
    CartPole,
    Gridworld(Gridworld),
}

impl LabEnv {
    pub fn from_args(env: &str, map: Option<&str>) -> Result<LabEnv, String> {
        match env {
            "cartpole" => Ok(LabEnv::CartPole),
            "gridworld" => {
                let map = load_map(map.ok_or("--map is required for the gridworld")?)?;
                Ok(LabEnv::Gridworld(Gridworld::new(map, Features::OneHot)))
            }
            other => Err(format!(
                "--env: unknown environment '{other}' (cartpole, gridworld)"
            )),
        }
    }
}

/// Stop rule and callbacks of one run.
pub struct RunPlan<'a> {
    pub max_steps: u64,
    /// Stop as soon as the run is solved (benchmarks), or run all `max_steps` (training).
    pub stop_when_solved: bool,
    pub on_update: &'a mut dyn FnMut(&UpdateReport, f64),
    /// Parameter changes to replay: (updates done before it, name, value).
    pub changes: &'a [ParamChange],
}

/// A live parameter change, applied after a given number of updates (as a lab page records it).
#[derive(Debug, Clone, PartialEq)]
pub struct ParamChange {
    pub after_update: u64,
    pub name: String,
    pub value: f64,
}

/// Parses `UPDATE:NAME=VALUE`.
pub fn parse_change(text: &str) -> Result<ParamChange, String> {
    let bad = || format!("--at: '{text}' is not of the form UPDATE:NAME=VALUE");
    let (update, assignment) = text.split_once(':').ok_or_else(bad)?;
    let (name, value) = assignment.split_once('=').ok_or_else(bad)?;
    Ok(ParamChange {
        after_update: update.trim().parse().map_err(|_| bad())?,
        name: name.trim().to_string(),
        value: value
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(bad)?,
    })
}

/// Trains one seed; the clock stops for the confirming evaluation, which is not timed.
pub fn run_seed(
    env: &LabEnv,
    algorithm: Algorithm,
    params: &ParamValues,
    seed: u64,
    plan: RunPlan,
) -> Result<SeedSummary, String> {
    match env {
        LabEnv::CartPole => {
            Ok(run_generic(CartPole::default(), algorithm, params, seed, plan, true)?.0)
        }
        LabEnv::Gridworld(grid) => {
            let (mut summary, mut trainer) =
                run_generic(grid.clone(), algorithm, params, seed, plan, false)?;
            let (exact, optimal) = exact_and_optimal_value(&mut trainer, grid, params.get("gamma"));
            summary.exact_value = Some(exact);
            summary.optimal_value = Some(optimal);
            Ok(summary)
        }
    }
}

fn run_generic<E: Env>(
    prototype: E,
    algorithm: Algorithm,
    params: &ParamValues,
    seed: u64,
    plan: RunPlan,
    solvable: bool,
) -> Result<(SeedSummary, PolicyGradient<E>), String> {
    let mut trainer = PolicyGradient::new(algorithm, params.clone(), prototype.clone(), seed);
    let mut summary = SeedSummary {
        seed,
        env_steps: 0,
        seconds: 0.0,
        steps_to_solve: None,
        seconds_to_solve: None,
        eval_return: None,
        exact_value: None,
        optimal_value: None,
    };
    let mut timed = 0.0;
    let mut updates = 0;
    while trainer.env_steps() < plan.max_steps {
        for change in plan.changes.iter().filter(|c| c.after_update == updates) {
            trainer
                .set_param(&change.name, change.value)
                .map_err(|e| format!("--at {updates}:{}: {e}", change.name))?;
        }
        updates += 1;
        let started = Instant::now();
        let report = trainer.step().map_err(|e| format!("seed {seed}: {e}"))?;
        timed += started.elapsed().as_secs_f64();
        (plan.on_update)(&report, timed);
        let window_solved =
            report.episodes >= 20 && report.mean_return.is_some_and(|r| r >= CARTPOLE_SOLVED);
        if solvable && window_solved && summary.steps_to_solve.is_none() {
            let eval = trainer
                .evaluate(&prototype, EVAL_EPISODES, seed + 10_000)
                .map_err(|e| e.to_string())?;
            if eval >= CARTPOLE_SOLVED {
                summary.steps_to_solve = Some(report.env_steps);
                summary.seconds_to_solve = Some(timed);
                if plan.stop_when_solved {
                    break;
                }
            }
        }
    }
    summary.env_steps = trainer.env_steps();
    summary.seconds = timed;
    if solvable {
        summary.eval_return = Some(
            trainer
                .evaluate(&prototype, EVAL_EPISODES, seed + 10_000)
                .map_err(|e| e.to_string())?,
        );
    }
    Ok((summary, trainer))
}

/// The exact value of a trainer's current policy on a gridworld, and the optimal value.
pub fn exact_and_optimal_value(
    trainer: &mut PolicyGradient<Gridworld>,
    grid: &Gridworld,
    gamma: f64,
) -> (f64, f64) {
    let mdp = grid.layout().model();
    let policy = trainer.policy_table();
    let exact = mdp.start.dot(
        &evaluate(&mdp, &policy, gamma).expect("a softmax policy with gamma < 1 is evaluable"),
    );
    let optimal = value_iteration(&mdp, gamma, 1e-12, 1_000_000)
        .expect("value iteration converges for gamma < 1");
    (exact, mdp.start.dot(&optimal.values))
}

pub fn parse_seeds(text: &str) -> Result<Vec<u64>, String> {
    let bad = || format!("--seeds: '{text}' is not a seed range like 0-7");
    let (start, end) = text.split_once('-').ok_or_else(bad)?;
    let (start, end): (u64, u64) = (
        start.trim().parse().map_err(|_| bad())?,
        end.trim().parse().map_err(|_| bad())?,
    );
    if end < start || end - start >= 256 {
        return Err(format!(
            "--seeds: '{text}' must go upwards and name at most 256 seeds"
        ));
    }
    Ok((start..=end).collect())
}

pub fn build_params(
    algorithm: Algorithm,
    assignments: &[String],
    steps: u64,
) -> Result<ParamValues, String> {
    let mut params = algorithm.default_params();
    params
        .set("total_steps", steps as f64)
        .map_err(|e| format!("--steps: {e}"))?;
    for assignment in assignments {
        params
            .assign(assignment)
            .map_err(|e| format!("--set {assignment}: {e}"))?;
    }
    Ok(params)
}

fn report_line(report: &UpdateReport, seed: u64, seconds: f64) -> String {
    let mut line = serde_json::to_value(report).expect("reports serialise");
    line["seed"] = json!(seed);
    line["wall_seconds"] = json!(seconds);
    line.to_string()
}

/// Columns before the scalar figures.
const CSV_COUNTERS: [&str; 3] = ["update", "env_steps", "episodes"];

pub fn csv_header() -> String {
    CSV_COUNTERS
        .iter()
        .chain(&SCALAR_NAMES)
        .copied()
        .collect::<Vec<_>>()
        .join(",")
}

/// One CSV row of a report; absent figures are empty cells.
pub fn csv_row(report: &UpdateReport) -> String {
    let counters = [report.update, report.env_steps, report.episodes].map(|n| n.to_string());
    let scalars = report
        .scalars()
        .map(|value| value.map(|v| json!(v).to_string()).unwrap_or_default());
    counters
        .into_iter()
        .chain(scalars)
        .collect::<Vec<_>>()
        .join(",")
}

pub fn list_params(args: &TrainArgs) -> Result<(), String> {
    let algorithm: Algorithm = args.algo.parse().map_err(|e| format!("--algo: {e}"))?;
    println!(
        "{}",
        serde_json::to_string_pretty(&algorithm.schema()).expect("schemas serialise")
    );
    Ok(())
}

pub fn run(args: &TrainArgs) -> Result<(), String> {
    let algorithm: Algorithm = args.algo.parse().map_err(|e| format!("--algo: {e}"))?;
    let env = LabEnv::from_args(&args.env, args.map.as_deref())?;
    let params = build_params(algorithm, &args.set, args.steps)?;
    let seeds = match &args.seeds {
        Some(range) => parse_seeds(range)?,
        None => vec![args.seed],
    };
    if args.record.is_some() && seeds.len() > 1 {
        return Err("--record takes one seed: record seeds one run at a time".into());
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).map_err(|e| format!("--out {}: {e}", dir.display()))?;
    }
    let show_progress = !args.json && seeds.len() == 1 && std::io::stderr().is_terminal();
    let results: Vec<Result<SeedSummary, String>> = std::thread::scope(|scope| {
        let handles: Vec<_> = seeds
            .iter()
            .map(|&seed| {
                let (env, params) = (&env, &params);
                scope.spawn(move || train_seed(env, algorithm, params, seed, args, show_progress))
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
            "params": params.iter().map(|(name, value)| (name.to_string(), json!(value))).collect::<serde_json::Map<_, _>>(),
            "seeds": summaries,
            "steps_to_solve": quartiles(summaries.iter().map(|s| s.steps_to_solve.map(|v| v as f64))),
            "seconds_to_solve": quartiles(summaries.iter().map(|s| s.seconds_to_solve)),
        }
    });
    println!(
        "{}",
        if args.json {
            summary.to_string()
        } else {
            serde_json::to_string_pretty(&summary).unwrap()
        }
    );
    Ok(())
}

/// The recording of a headless run: the same entities as the lab's, to a file and, if asked,
/// to a viewer.
fn start_recording(
    path: &std::path::Path,
    args: &TrainArgs,
    algorithm: Algorithm,
    params: &ParamValues,
    seed: u64,
) -> Result<crate::recorder::Recorder, String> {
    let started = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let id = format!("train-{started:x}-seed{seed}");
    let name = format!("{} {} seed {seed}", args.env, algorithm.name());
    let params: serde_json::Map<String, Value> = params
        .iter()
        .map(|(n, v)| (n.to_string(), json!(v)))
        .collect();
    let config = json!({ "env": args.env, "map": args.map, "algo": algorithm.name(), "seed": seed, "params": params, "at": args.at });
    crate::recorder::Recorder::start(path, args.rerun_url.as_deref(), &id, &name, &config)
        .map_err(|e| format!("--record: {e}"))
}

fn train_seed(
    env: &LabEnv,
    algorithm: Algorithm,
    params: &ParamValues,
    seed: u64,
    args: &TrainArgs,
    progress: bool,
) -> Result<SeedSummary, String> {
    let mut csv = match &args.out {
        Some(dir) => {
            let path = dir.join(format!("metrics_seed{seed}.csv"));
            let mut file =
                std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            writeln!(file, "{}", csv_header()).map_err(|e| e.to_string())?;
            Some(file)
        }
        None => None,
    };
    let mut write_error = None;
    let recorder = match &args.record {
        Some(path) => Some(start_recording(path, args, algorithm, params, seed)?),
        None => None,
    };
    let mut on_update = |report: &UpdateReport, seconds: f64| {
        if let Some(recorder) = &recorder {
            recorder.log_update(report);
        }
        if args.json {
            println!("{}", report_line(report, seed, seconds));
        }
        if let Some(file) = csv.as_mut()
            && let Err(e) = writeln!(file, "{}", csv_row(report))
        {
            write_error.get_or_insert(e.to_string());
        }
        if progress {
            let done = report.env_steps as f64 / args.steps as f64;
            let bar = "#".repeat((done * 30.0) as usize);
            eprint!(
                "\r[{bar:<30}] {:>8} steps  return {:>7.1}",
                report.env_steps,
                report.mean_return.unwrap_or(0.0)
            );
        }
    };
    let changes: Vec<ParamChange> = args
        .at
        .iter()
        .map(|c| parse_change(c))
        .collect::<Result<_, _>>()?;
    let plan = RunPlan {
        max_steps: args.steps,
        stop_when_solved: false,
        on_update: &mut on_update,
        changes: &changes,
    };
    let summary = run_seed(env, algorithm, params, seed, plan)?;
    if let Some(recorder) = recorder {
        for change in &changes {
            recorder.log_text(
                change.after_update,
                &format!(
                    "{} = {} from update {}",
                    change.name,
                    change.value,
                    change.after_update + 1
                ),
            );
        }
        recorder.finish();
    }
    if progress {
        eprintln!();
    }
    match write_error {
        Some(e) => Err(format!("writing metrics: {e}")),
        None => Ok(summary),
    }
}

/// Median and quartiles of the values present, and how many are missing (unsolved seeds).
pub fn quartiles(values: impl Iterator<Item = Option<f64>>) -> Value {
    let all: Vec<Option<f64>> = values.collect();
    let mut present: Vec<f64> = all.iter().flatten().copied().collect();
    present.sort_by(f64::total_cmp);
    let quantile = |q: f64| -> Option<f64> {
        if present.is_empty() {
            return None;
        }
        let position = q * (present.len() - 1) as f64;
        let (low, high) = (position.floor() as usize, position.ceil() as usize);
        Some(present[low] + (present[high] - present[low]) * (position - low as f64))
    };
    json!({
        "median": quantile(0.5), "q1": quantile(0.25), "q3": quantile(0.75),
        "max": present.last(), "missing": all.len() - present.len(),
    })
}
