//! `policylab theory`: the exact theory labs, one computation each, printed as JSON.

use super::simulate::load_map;
use labs::env::cartpole::CartPole;
use labs::env::gridworld::GridLayout;
use labs::pg::schema::Algorithm;
use labs::pg::trainer::PolicyGradient;
use labs::tabular::value_iteration::value_iteration;
use labs::theory::clipped_objective::{curve, ratio_histogram};
use labs::theory::importance_sampling::{horizon_sweep, mixture};
use labs::theory::surrogate::{Baseline, default_path, tenths};
use serde_json::json;

#[derive(Debug, clap::Args)]
pub struct TheoryArgs {
    #[command(subcommand)]
    pub lab: TheoryLab,
}

#[derive(Debug, clap::Subcommand)]
pub enum TheoryLab {
    /// The surrogate L_pi(pi'), the true improvement J(pi') - J(pi), the mean KL and the
    /// improvement bound along pi_alpha = (1 - alpha) uniform + alpha greedy(A^uniform).
    Surrogate(SurrogateArgs),
    /// Importance weights over horizons 1..T: pi uniform, pi' = (1 - mix) pi + mix optimal;
    /// trajectory, per-decision and single-step weights, and J(pi') estimated from pi's samples.
    Is(ImportanceArgs),
    /// L^CLIP against r A for A = +1 and A = -1 with the flat regions, and the histogram of
    /// the ratios a real PPO-Clip update on CartPole left, after its first and its last update.
    Clip(ClipArgs),
}

#[derive(Debug, clap::Args)]
pub struct ClipArgs {
    /// The clip range epsilon.
    #[arg(long, default_value_t = 0.2)]
    pub eps: f64,
    /// PPO-Clip updates to run for the ratio histograms.
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..=200))]
    pub updates: u32,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print JSON (the only output format).
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, clap::Args)]
pub struct ImportanceArgs {
    /// A shipped map's name or a map file.
    #[arg(long)]
    pub map: String,
    /// How far pi' moves from the uniform pi towards the optimal policy, 0 to 1.
    #[arg(long, default_value_t = 0.3)]
    pub mix: f64,
    /// The discount factor, below 1.
    #[arg(long, default_value_t = 0.9)]
    pub gamma: f64,
    /// The longest horizon T.
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..=200))]
    pub horizon: u32,
    /// Trajectories sampled from pi.
    #[arg(long, default_value_t = 2000, value_parser = clap::value_parser!(u32).range(2..=100_000))]
    pub samples: u32,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print JSON (the only output format).
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, clap::Args)]
pub struct SurrogateArgs {
    /// A shipped map's name or a map file.
    #[arg(long)]
    pub map: String,
    /// The discount factor, below 1.
    #[arg(long, default_value_t = 0.9)]
    pub gamma: f64,
    /// Print JSON (the only output format).
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &TheoryArgs) -> Result<(), String> {
    match &args.lab {
        TheoryLab::Surrogate(args) => {
            let mdp = GridLayout::new(load_map(Some(&args.map))?).model();
            let candidates =
                default_path(&mdp, args.gamma, &tenths()).map_err(|e| format!("--gamma: {e}"))?;
            println!("{}", json!({ "candidates": candidates }));
            Ok(())
        }
        TheoryLab::Is(args) => importance_sampling(args),
        TheoryLab::Clip(args) => clip(args),
    }
}

fn importance_sampling(args: &ImportanceArgs) -> Result<(), String> {
    if !(0.0..=1.0).contains(&args.mix) {
        return Err(format!(
            "--mix: {} is out of range: allowed 0 to 1",
            args.mix
        ));
    }
    let mdp = GridLayout::new(load_map(Some(&args.map))?).model();
    let behaviour = mdp.uniform_policy();
    let optimal = value_iteration(&mdp, args.gamma, 1e-10, 1_000_000)
        .map_err(|e| format!("--gamma: {e}"))?
        .policy;
    let target = mixture(&behaviour, &optimal, args.mix);
    let mean_kl = Baseline::new(&mdp, behaviour.clone(), args.gamma)
        .and_then(|baseline| baseline.compare(&target))
        .map_err(|e| format!("--gamma: {e}"))?
        .mean_kl;
    let mut rng = labs::seeded_rng(args.seed);
    let horizons = horizon_sweep(
        &mdp,
        &behaviour,
        &target,
        args.gamma,
        args.horizon as usize,
        args.samples as usize,
        &mut rng,
    );
    println!("{}", json!({ "mean_kl": mean_kl, "horizons": horizons }));
    Ok(())
}

fn clip(args: &ClipArgs) -> Result<(), String> {
    let algorithm = Algorithm::PpoClip;
    let mut params = algorithm.default_params();
    params
        .set("clip_eps", args.eps)
        .map_err(|e| format!("--eps: {e}"))?;
    let mut trainer = PolicyGradient::new(algorithm, params, CartPole::default(), args.seed);
    let mut histograms = Vec::new();
    for update in 1..=args.updates {
        trainer.step().map_err(|e| e.to_string())?;
        if update == 1 || update == args.updates {
            let ratios = trainer.last_rollout_ratios();
            histograms.push(
                json!({ "update": update, "histogram": ratio_histogram(&ratios, args.eps, 40) }),
            );
        }
    }
    let curves =
        json!({ "positive": curve(1.0, args.eps, 101), "negative": curve(-1.0, args.eps, 101) });
    println!(
        "{}",
        json!({ "eps": args.eps, "curves": curves, "ratios": histograms })
    );
    Ok(())
}
