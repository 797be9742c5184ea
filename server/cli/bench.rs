//! `policylab bench`: speed figures of the engine, printed as JSON or a table. Figures, not
//! pass/fail: compare them over time on the same machine.

use super::CliError;
use crate::runs::headless::{RunPlan, quartiles, run_seed};
use crate::runs::registry::{self, Environment};
use labs::env::cartpole::CartPole;
use labs::env::vec_env::VecEnv;
use labs::nn::mlp::{Activation, Mlp, MlpConfig, Tape};
use labs::pg::gae::gae_in_place;
use labs::pg::schema::Algorithm;
use serde_json::{Value, json};
use std::time::{Duration, Instant};

const GROUPS: [&str; 8] = [
    "ppo",
    "watch",
    "gae",
    "env",
    "nn",
    "theory",
    "imitation",
    "irl",
];
/// Not part of a plain `policylab bench`: it takes a minute and the whole machine.
const LOAD: &str = "load";
const SEEDS: u64 = 10;
const BUDGET: u64 = 100_000;

#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Run only one group of benchmarks (`load`, a minute of a simulated classroom, runs only
    /// this way).
    #[arg(long, value_parser = groups())]
    pub only: Option<String>,
    /// Print JSON figures instead of a table.
    #[arg(long)]
    pub json: bool,
    /// How long `--only load` keeps its classroom going.
    #[arg(long, default_value_t = 60)]
    pub seconds: u64,
}

pub fn run(args: &BenchArgs) -> Result<(), CliError> {
    let groups: Vec<&str> = match args.only.as_deref() {
        None => GROUPS.to_vec(),
        Some(group) => vec![group],
    };
    measure(args, &groups).map_err(CliError::Failed)
}

/// The names `--only` takes: each group of a plain `policylab bench`, and `load`.
fn groups() -> clap::builder::PossibleValuesParser {
    clap::builder::PossibleValuesParser::new(GROUPS.into_iter().chain([LOAD]))
}

/// The figures of `groups`, printed; a measurement that fails says why.
fn measure(args: &BenchArgs, groups: &[&str]) -> Result<(), String> {
    let mut figures = serde_json::Map::new();
    for &group in groups {
        match group {
            "ppo" => {
                figures.insert(
                    "cartpole_ppo_zoo".into(),
                    solve_figures(Algorithm::PpoClip, &["anneal_clip=1"])?,
                );
                figures.insert(
                    "cartpole_ppo_kl".into(),
                    solve_figures(Algorithm::PpoKl, &[])?,
                );
                figures.insert("cartpole_trpo".into(), solve_figures(Algorithm::Trpo, &[])?);
            }
            "watch" => {
                figures.insert("watched_run".into(), super::watch_bench::watched_run()?);
                figures.insert("recorded_run".into(), super::watch_bench::recorded_run()?);
            }
            "gae" => {
                figures.insert("gae".into(), gae_throughput());
            }
            "env" => {
                figures.insert("cartpole_vec_env".into(), cartpole_vec_env());
            }
            "theory" => {
                figures.insert("theory_400_states".into(), theory_timings()?);
            }
            "imitation" => {
                figures.insert("imitation".into(), imitation_timings()?);
            }
            "irl" => {
                figures.insert("maxent_irl_1024_states".into(), irl_timings()?);
            }
            LOAD => {
                let classroom = super::load_bench::classroom(args.seconds)?;
                figures.insert("classroom_load".into(), classroom);
            }
            _ => {
                figures.insert("nn_forward_backward".into(), nn_forward_backward());
            }
        }
    }
    figures.insert("machine".into(), json!(labs::kernels::this_machine()));
    let figures = Value::Object(figures);
    if args.json {
        println!("{figures}");
    } else {
        println!(
            "{}",
            serde_json::to_string_pretty(&figures).expect("figures serialise")
        );
    }
    Ok(())
}

/// Repeats `work` for at least `budget` and returns repetitions per second.
fn rate(budget: Duration, mut work: impl FnMut()) -> f64 {
    work();
    let start = Instant::now();
    let mut repetitions = 0u64;
    while start.elapsed() < budget {
        work();
        repetitions += 1;
    }
    repetitions as f64 / start.elapsed().as_secs_f64()
}

/// A 20 x 20 open map with slip 0.1: 400 states, the largest the labs promise to be quick on.
fn open_400_states() -> Result<labs::env::gridworld::GridLayout, String> {
    let rows: Vec<String> = (0..20)
        .map(|r| match r {
            0 => format!("S{}", ".".repeat(19)),
            19 => format!("{}G", ".".repeat(19)),
            _ => ".".repeat(20),
        })
        .collect();
    let map = labs::env::gridworld::GridMap::parse(&format!("slip = 0.1\n{}\n", rows.join("\n")))
        .map_err(|e| e.to_string())?;
    Ok(labs::env::gridworld::GridLayout::new(map))
}

/// Behavioral cloning of the CartPole controller on 10,000 samples (20 episodes of 500 steps)
/// to its stopping rule, and one DAgger round on the 400-state map (the mean of ten rounds, with
/// retraining, evaluation and the BC comparison). One thread.
fn imitation_timings() -> Result<Value, String> {
    use labs::imitation::bc::{Dataset, Imitator, MlpClone, mlp_schema};
    use labs::imitation::lab::{DaggerSession, ImitationLab, Setting};
    let mut rng = labs::seeded_rng(0);
    let data = Dataset::from_trajectories(&labs::imitation::experts::demonstrate_cartpole(
        20, &mut rng,
    ));
    let start = Instant::now();
    let mut clone = MlpClone::new(
        4,
        2,
        labs::params::ParamValues::defaults(mlp_schema()),
        &mut rng,
    );
    let epochs = clone.fit(&data, &mut rng).len();
    let bc_seconds = start.elapsed().as_secs_f64();
    let layout = open_400_states()?;
    let mut params = labs::params::ParamValues::defaults(ImitationLab::Dagger.schema(true));
    params.set("rounds", 10.0).map_err(|e| e.to_string())?;
    let setting = Setting::Gridworld {
        layout: &layout,
        demonstrations: None,
    };
    // The session solves for the expert once; the rounds are what is timed.
    let mut session = DaggerSession::new(setting, &params, &mut rng)?;
    let start = Instant::now();
    while !session.finished() {
        session.round(&mut rng);
    }
    let round_seconds = start.elapsed().as_secs_f64() / session.rounds() as f64;
    Ok(json!({
        "bc_cartpole_samples": data.len(),
        "bc_cartpole_epochs": epochs,
        "bc_cartpole_seconds": bc_seconds,
        "dagger_round_400_states_ms": 1000.0 * round_seconds,
    }))
}

/// MaxEnt IRL on a 32 x 32 open map with slip 0.1 (1024 states), horizon 100, one-hot features,
/// from the exact visits of the soft-optimal expert under the map's reward (the goal in the
/// far corner): milliseconds per iteration (both passes and the step; the median, mean and
/// fastest of 50) and the seconds of a whole run to the default stopping rule. One thread.
fn irl_timings() -> Result<Value, String> {
    use labs::env::gridworld::{Features, GridLayout, GridMap};
    use labs::irl::lab::FeatureSet;
    use labs::irl::maxent::{MaxEntIrl, StoppingRule};
    use labs::tabular::soft_value_iteration::{occupancy, soft_value_iteration};
    const HORIZON: usize = 100;
    let rows: Vec<String> = (0..32)
        .map(|r| match r {
            0 => format!("S{}", ".".repeat(31)),
            31 => format!("{}G", ".".repeat(31)),
            _ => ".".repeat(32),
        })
        .collect();
    // A step costs 1 and the goal pays 10 a step: the soft-optimal expert heads for it rather
    // than wander.
    let text = format!(
        "slip = 0.1\nstep_reward = -1\ngoal_reward = 10\n{}\n",
        rows.join("\n")
    );
    let layout = GridLayout::new(GridMap::parse(&text).map_err(|e| e.to_string())?);
    let start = layout.model().start;
    let dynamics = std::sync::Arc::new(layout.slip_dynamics());
    let expert = soft_value_iteration(&*dynamics, &layout.state_reward(), HORIZON, 1.0);
    let (per_step, _) = occupancy(&*dynamics, &expert.policy, &start, 1.0);
    let visits = per_step[..HORIZON].iter().sum();
    let features = FeatureSet::one(Features::OneHot).sparse(&layout);
    let irl = MaxEntIrl::from_visitation(dynamics, features, start, visits, HORIZON, 1.0)?;
    // Each iteration timed on its own: the median says what an iteration costs on a machine
    // that other work interrupts now and then; the mean and the fastest are given beside it.
    let mut timed = irl.clone();
    let mut iterations: Vec<f64> = (0..50)
        .map(|_| {
            let start = Instant::now();
            timed.step();
            1000.0 * start.elapsed().as_secs_f64()
        })
        .collect();
    iterations.sort_by(f64::total_cmp);
    let mean_ms = iterations.iter().sum::<f64>() / iterations.len() as f64;
    let mut whole = irl;
    let start = Instant::now();
    let reports = whole.run(StoppingRule::for_horizon(HORIZON));
    Ok(json!({
        "iteration_ms": crate::runs::headless::quantile(&iterations, 0.5),
        "iteration_ms_mean": mean_ms,
        "iteration_ms_fastest": iterations[0],
        "run_seconds": start.elapsed().as_secs_f64(),
        "run_iterations": reports.len(),
        "final_visitation_gap": reports.last().map(|r| r.visitation_gap),
    }))
}

/// Milliseconds per exact computation of the theory labs on a 20 x 20 open map with slip 0.1
/// (400 states), on one thread: what one slider move recomputes.
fn theory_timings() -> Result<Value, String> {
    let layout = open_400_states()?;
    let mdp = layout.model();
    let milliseconds = |work: &mut dyn FnMut()| 1000.0 / rate(Duration::from_millis(500), work);
    let mut one_candidate = || {
        let baseline = labs::theory::surrogate::Baseline::new(&mdp, mdp.uniform_policy(), 0.9)
            .expect("gamma < 1");
        let _ = baseline.compare(&mdp.uniform_policy());
    };
    let mut whole_path = || {
        let _ =
            labs::theory::surrogate::default_path(&mdp, 0.9, &labs::theory::surrogate::tenths());
    };
    let uniform = mdp.uniform_policy();
    let mut weight_moments = || {
        let _ =
            labs::theory::importance_sampling::exact_weight_moments(&mdp, &uniform, &uniform, 20);
    };
    let lab_default = |lab: labs::theory::TheoryLab| {
        let params = labs::params::ParamValues::defaults(lab.schema());
        milliseconds(&mut || {
            let _ = lab.compute(Some(&layout), &params, 0);
        })
    };
    Ok(json!({
        "map": "20 x 20 open, slip 0.1",
        "surrogate_one_candidate_ms": milliseconds(&mut one_candidate),
        "surrogate_default_path_ms": milliseconds(&mut whole_path),
        "importance_weight_moments_t20_ms": milliseconds(&mut weight_moments),
        "is_default_ms": lab_default(labs::theory::TheoryLab::ImportanceSampling),
        "gae_bias_default_ms": lab_default(labs::theory::TheoryLab::GaeBias),
    }))
}

/// Forward and backward passes of the 4-64-64-2 tanh network of the CartPole policy, batch 256.
fn nn_forward_backward() -> Value {
    let batch = 256;
    let config = MlpConfig {
        sizes: vec![4, 64, 64, 2],
        activation: Activation::Tanh,
        hidden_gain: 2f64.sqrt(),
        output_gain: 0.01,
    };
    let net = Mlp::<f32>::new(&config, &mut labs::seeded_rng(0));
    let input: Vec<f32> = (0..4 * batch)
        .map(|i| ((i * 37 % 101) as f32 / 50.0) - 1.0)
        .collect();
    let d_output = vec![1.0f32 / batch as f32; 2 * batch];
    let mut grad = vec![0.0f32; net.num_params()];
    let mut tape = Tape::default();
    let passes_per_second = rate(Duration::from_secs(2), || {
        net.forward(&input, batch, &mut tape);
        net.backward(&mut tape, &d_output, &mut grad);
    });
    json!({
        "network": "4-64-64-2 tanh, f32",
        "batch": batch,
        "samples_per_second": (passes_per_second * batch as f64).round(),
    })
}

/// Steps and seconds to solve CartPole-v1 for 10 seeds on one thread, then the training speed
/// of one fixed 100k-step run, with the `extra` assignments over the schema's defaults. Those
/// defaults are rl-zoo's PPO configuration except for the clip range's annealing, which the
/// headline adds (the web lab leaves it off so that the epsilon slider means what it shows).
fn solve_figures(algorithm: Algorithm, extra: &[&str]) -> Result<Value, String> {
    let assignments: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
    let lab = registry::run_kind(algorithm.name()).map_err(|e| e.error)?;
    let params = super::train::build_params(lab, Environment::CartPole, &assignments, Some(BUDGET))
        .map_err(|e| e.to_string())?;
    let mut seeds = Vec::new();
    for seed in 0..SEEDS {
        let plan = RunPlan {
            max_steps: BUDGET,
            stop_when_solved: true,
            on_update: &mut |_, _| {},
            changes: &[],
        };
        seeds.push(run_seed(None, algorithm, &params, seed, plan).map_err(|e| e.to_string())?);
    }
    let plan = RunPlan {
        max_steps: BUDGET,
        stop_when_solved: false,
        on_update: &mut |_, _| {},
        changes: &[],
    };
    let fixed = run_seed(None, algorithm, &params, 0, plan).map_err(|e| e.to_string())?;
    let solved_steps = quartiles(seeds.iter().map(|s| s.steps_to_solve.map(|v| v as f64)));
    let solved_seconds = quartiles(seeds.iter().map(|s| s.seconds_to_solve));
    Ok(json!({
        "algorithm": algorithm.name(),
        "seeds": seeds.iter().map(|s| json!({
            "seed": s.seed, "steps_to_solve": s.steps_to_solve, "seconds_to_solve": s.seconds_to_solve, "eval_return": s.eval_return,
        })).collect::<Vec<_>>(),
        "unsolved_seeds": solved_steps["missing"],
        "median_seconds_to_solve": solved_seconds["median"],
        "max_seconds_to_solve": solved_seconds["max"],
        "median_steps_to_solve": solved_steps["median"],
        "max_steps_to_solve": if solved_steps["missing"] == 0 { solved_steps["max"].clone() } else { Value::Null },
        "steps_per_second": (fixed.env_steps as f64 / fixed.seconds).round(),
    }))
}

/// GAE over a 2048-step x 8-environment buffer with episode ends sprinkled in.
fn gae_throughput() -> Value {
    let (num_envs, steps) = (8, 2048);
    let n = num_envs * steps;
    let rewards: Vec<f32> = (0..n).map(|i| (i % 7) as f32 * 0.1).collect();
    let values: Vec<f32> = (0..n).map(|i| (i % 5) as f32 * 0.2).collect();
    let next_values: Vec<f32> = (0..n).map(|i| (i % 3) as f32 * 0.3).collect();
    let ended: Vec<bool> = (0..n).map(|i| i % 97 == 0).collect();
    let (mut advantages, mut returns) = (vec![0.0; n], vec![0.0; n]);
    let per_second = rate(Duration::from_secs(1), || {
        gae_in_place(
            num_envs,
            &rewards,
            &values,
            &next_values,
            &ended,
            0.99,
            0.95,
            &mut advantages,
            &mut returns,
        );
    });
    json!({ "buffer": format!("{steps} steps x {num_envs} envs"), "samples_per_second": (per_second * n as f64).round() })
}

/// Vectorized CartPole stepping with auto-reset, 8 environments, fixed actions.
fn cartpole_vec_env() -> Value {
    let mut venv = VecEnv::new(CartPole::default(), 8, 0);
    let (mut outcomes, mut finished) = (Vec::new(), Vec::new());
    let actions = [0, 1, 1, 0, 1, 0, 0, 1];
    let per_second = rate(Duration::from_secs(1), || {
        venv.step(&actions, &mut outcomes, &mut finished)
            .expect("valid actions");
        finished.clear();
    });
    json!({ "num_envs": 8, "env_steps_per_second": (per_second * 8.0).round() })
}
