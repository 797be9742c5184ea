//! Runs without a server: one policy-gradient seed trained to its budget (or until solved),
//! with its steps and seconds to solve, and any lab job driven to its end. `policylab train`
//! and `policylab bench` share them.

use crate::error::Refused;
use labs::env::Env;
use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, GridMap, Gridworld};
use labs::job::{Job, StepReport};
use labs::params::ParamValues;
use labs::pg::schema::Algorithm;
use labs::pg::trainer::{PolicyGradient, UpdateReport};
use labs::tabular::policy_evaluation::evaluate;
use labs::tabular::value_iteration::value_iteration;
use serde::Serialize;
use serde_json::{Value, json};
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

/// Parses `UPDATE:NAME=VALUE`. Every error of a headless run is a refusal of what it was
/// given: a change the lab does not take, or a computation its parameters make impossible.
pub fn parse_change(text: &str) -> Result<ParamChange, Refused> {
    let bad = || {
        Refused(format!(
            "--at: '{text}' is not of the form UPDATE:NAME=VALUE"
        ))
    };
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

/// Trains one seed on CartPole (no map) or a gridworld; the clock stops for the confirming
/// evaluation, which is not timed.
pub fn run_seed(
    grid: Option<&GridMap>,
    algorithm: Algorithm,
    params: &ParamValues,
    seed: u64,
    plan: RunPlan,
) -> Result<SeedSummary, Refused> {
    match grid {
        None => Ok(run_generic(CartPole::default(), algorithm, params, seed, plan, true)?.0),
        Some(map) => {
            let grid = Gridworld::new(map.clone(), Features::OneHot);
            let (mut summary, mut trainer) =
                run_generic(grid.clone(), algorithm, params, seed, plan, false)?;
            let (exact, optimal) =
                exact_and_optimal_value(&mut trainer, &grid, params.get("gamma"))?;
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
) -> Result<(SeedSummary, PolicyGradient<E>), Refused> {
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
                .map_err(|e| Refused(format!("--at {updates}:{}: {e}", change.name)))?;
        }
        updates += 1;
        let started = Instant::now();
        let report = trainer
            .step()
            .map_err(|e| Refused(format!("seed {seed}: {e}")))?;
        timed += started.elapsed().as_secs_f64();
        (plan.on_update)(&report, timed);
        let window_solved =
            report.episodes >= 20 && report.mean_return.is_some_and(|r| r >= CARTPOLE_SOLVED);
        if solvable && window_solved && summary.steps_to_solve.is_none() {
            let eval = trainer
                .evaluate(&prototype, EVAL_EPISODES, seed)
                .map_err(|e| Refused(e.to_string()))?;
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
                .evaluate(&prototype, EVAL_EPISODES, seed)
                .map_err(|e| Refused(e.to_string()))?,
        );
    }
    Ok((summary, trainer))
}

/// The exact value of a trainer's current policy on a gridworld, and the optimal value; an
/// error when gamma = 1 and some state never reaches a terminal state.
pub fn exact_and_optimal_value(
    trainer: &mut PolicyGradient<Gridworld>,
    grid: &Gridworld,
    gamma: f64,
) -> Result<(f64, f64), Refused> {
    let mdp = grid.layout().model();
    let cannot = |e| {
        Refused(format!(
            "the exact value with gamma = {gamma} does not exist: {e}"
        ))
    };
    let exact = mdp
        .start
        .dot(&evaluate(&mdp, &trainer.policy_table(), gamma).map_err(cannot)?);
    let optimal = value_iteration(&mdp, gamma, 1e-12, 1_000_000).map_err(cannot)?;
    Ok((exact, mdp.start.dot(&optimal.values)))
}

/// Drives a job to its end, replaying `changes`, calling `on_step` with each step's index.
pub fn run_job(
    mut job: Box<dyn Job>,
    changes: &[ParamChange],
    on_step: &mut dyn FnMut(u64, &StepReport),
) -> Result<(), Refused> {
    for index in 1.. {
        for change in changes.iter().filter(|c| c.after_update + 1 == index) {
            job.set_param(&change.name, change.value).map_err(|e| {
                Refused(format!("--at {}:{}: {e}", change.after_update, change.name))
            })?;
        }
        let step = job.step().map_err(|e| Refused(e.to_string()))?;
        on_step(index, &step);
        if step.ended.is_some() {
            break;
        }
    }
    Ok(())
}

/// The q-quantile of sorted values, interpolating linearly between neighbours.
pub fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let position = q * last as f64;
    let (low, high) = (position.floor() as usize, position.ceil() as usize);
    Some(sorted[low] + (sorted[high] - sorted[low]) * (position - low as f64))
}

/// Median and quartiles of the values present, and how many are missing (unsolved seeds).
pub fn quartiles(values: impl Iterator<Item = Option<f64>>) -> Value {
    let all: Vec<Option<f64>> = values.collect();
    let mut present: Vec<f64> = all.iter().flatten().copied().collect();
    present.sort_by(f64::total_cmp);
    json!({
        "median": quantile(&present, 0.5), "q1": quantile(&present, 0.25), "q3": quantile(&present, 0.75),
        "max": present.last(), "missing": all.len() - present.len(),
    })
}
