//! The exact theory labs: what the lecture proves, computed on a gridworld's exact model. Each
//! lab is one computation with one parameter schema, which the command line, the JSON API and
//! validation share.

pub mod clipped_objective;
pub mod gae_bias;
pub mod importance_sampling;
pub mod surrogate;

use crate::env::cartpole::CartPole;
use crate::env::gridworld::{Features, GridLayout, Gridworld};
use crate::params::{ParamSpec, ParamValues};
use crate::pg::schema::Algorithm;
use crate::pg::trainer::PolicyGradient;
use crate::tabular::mdp::TabularMdp;
use crate::tabular::policy_iteration::policy_iteration;
use serde_json::{Value, json};

/// An index drawn with probability proportional to its weight (a start distribution, a row of
/// transition probabilities).
fn draw<'a>(weights: impl Iterator<Item = &'a f64>, rng: &mut crate::Rng) -> usize {
    let index = rand::distr::weighted::WeightedIndex::new(weights)
        .expect("probabilities are non-negative and sum to 1");
    rand::distr::Distribution::sample(&index, rng)
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TheoryLab {
    ImportanceSampling,
    Surrogate,
    GaeBias,
    Clip,
}

impl TheoryLab {
    pub const ALL: [TheoryLab; 4] = [
        TheoryLab::ImportanceSampling,
        TheoryLab::Surrogate,
        TheoryLab::GaeBias,
        TheoryLab::Clip,
    ];

    pub fn name(self) -> &'static str {
        match self {
            TheoryLab::ImportanceSampling => "is",
            TheoryLab::Surrogate => "surrogate",
            TheoryLab::GaeBias => "gae-bias",
            TheoryLab::Clip => "clip",
        }
    }

    pub fn parse(name: &str) -> Result<TheoryLab, String> {
        Self::ALL
            .into_iter()
            .find(|lab| lab.name() == name)
            .ok_or_else(|| {
                format!(
                    "unknown theory lab '{name}' ({})",
                    Self::ALL.map(Self::name).join(", ")
                )
            })
    }

    /// Whether the lab computes on a gridworld's model.
    pub fn needs_map(self) -> bool {
        self != TheoryLab::Clip
    }

    /// Every parameter is live: a change recomputes the lab at once.
    pub fn schema(self) -> Vec<ParamSpec> {
        let gamma = ParamSpec::float("gamma", 0.9, 0.0, 0.999, "discount factor gamma, below 1");
        let specs = match self {
            TheoryLab::ImportanceSampling => vec![
                ParamSpec::float(
                    "mix",
                    0.3,
                    0.0,
                    1.0,
                    "how far pi' moves from the uniform pi towards the optimal policy",
                ),
                gamma,
                ParamSpec::integer("horizon", 20.0, 1.0, 200.0, "the longest horizon T"),
                ParamSpec::integer(
                    "samples",
                    2000.0,
                    2.0,
                    100_000.0,
                    "trajectories sampled from pi",
                ),
            ],
            TheoryLab::Surrogate => vec![
                gamma,
                ParamSpec::integer(
                    "ppo_updates",
                    0.0,
                    0.0,
                    100.0,
                    "PPO-Clip updates on the map, each step checked against the bound",
                ),
                ParamSpec::integer(
                    "trpo_updates",
                    0.0,
                    0.0,
                    100.0,
                    "TRPO updates on the map, each step checked against the bound",
                ),
            ],
            TheoryLab::GaeBias => vec![
                gamma,
                // With the true values every estimator is exact on a map without slip; a value
                // off by half a unit shows lambda trading the bias away for variance.
                ParamSpec::float(
                    "value_bias",
                    0.5,
                    -10.0,
                    10.0,
                    "added to every state's true value V^pi",
                ),
                ParamSpec::float(
                    "value_noise",
                    0.0,
                    0.0,
                    10.0,
                    "standard deviation of each state's value error",
                ),
                ParamSpec::integer(
                    "horizon",
                    50.0,
                    1.0,
                    1000.0,
                    "rollout length T, where GAE is truncated",
                ),
                ParamSpec::integer(
                    "rollouts",
                    1000.0,
                    1.0,
                    100_000.0,
                    "rollouts sampled from the uniform policy",
                ),
            ],
            TheoryLab::Clip => vec![
                ParamSpec::float("clip_eps", 0.2, 0.0, 1.0, "clip range epsilon"),
                ParamSpec::integer(
                    "updates",
                    10.0,
                    1.0,
                    200.0,
                    "PPO-Clip updates on CartPole for the ratio histograms",
                ),
            ],
        };
        specs.into_iter().map(ParamSpec::live).collect()
    }

    /// The lab's figures as JSON; `layout` is the map for the labs that need one.
    pub fn compute(
        self,
        layout: Option<&GridLayout>,
        params: &ParamValues,
        seed: u64,
    ) -> Result<Value, String> {
        let layout = || layout.ok_or_else(|| format!("the {} lab needs a map", self.name()));
        match self {
            TheoryLab::Surrogate => surrogate_lab(layout()?, params, seed),
            TheoryLab::ImportanceSampling => importance(&layout()?.model(), params, seed),
            TheoryLab::GaeBias => gae_bias(layout()?, params, seed),
            TheoryLab::Clip => clip(params, seed),
        }
    }
}

/// The default path; what the page draws of it (the path again on a finer, logarithmic alpha,
/// V^pi, each pi_alpha and each bound's C); the path toward the worst actions on the same
/// alphas; and the trainers' steps when asked for.
fn surrogate_lab(layout: &GridLayout, params: &ParamValues, seed: u64) -> Result<Value, String> {
    let (mdp, gamma, alphas) = (layout.model(), params.get("gamma"), surrogate::tenths());
    let candidates = surrogate::default_path(&mdp, gamma, &alphas).map_err(|e| e.to_string())?;
    let (policies, values) =
        surrogate::path_policies(&mdp, gamma, &alphas).map_err(|e| e.to_string())?;
    // Near pi, where the bound can be positive, alpha runs over a log scale down to 1e-4.
    let mut fine: Vec<f64> = (0..=12)
        .map(|i| 1e-4 * 10f64.powf(f64::from(i) / 4.0))
        .chain(alphas.iter().copied().filter(|&a| a > 0.1))
        .collect();
    fine.sort_by(f64::total_cmp);
    let curve = surrogate::default_path(&mdp, gamma, &fine).map_err(|e| e.to_string())?;
    let worse = surrogate::worse_path(&mdp, gamma, &fine).map_err(|e| e.to_string())?;
    let grid = Gridworld::new(layout.map.clone(), Features::OneHot);
    let mut trainer_steps = serde_json::Map::new();
    for (algorithm, updates) in [
        (Algorithm::PpoClip, "ppo_updates"),
        (Algorithm::Trpo, "trpo_updates"),
    ] {
        if params.usize(updates) > 0 {
            let steps =
                surrogate::trainer_steps(&grid, algorithm, gamma, params.usize(updates), seed)?;
            trainer_steps.insert(algorithm.name().to_string(), json!(steps));
        }
    }
    Ok(json!({
        "candidates": candidates,
        "curve": curve,
        "worse_curve": worse,
        "penalties": candidates.iter().map(|c| c.comparison.penalty).collect::<Vec<_>>(),
        "policies": policies.iter().map(policy_rows).collect::<Vec<_>>(),
        "values": values.as_slice(),
        "trainer_steps": trainer_steps,
    }))
}

/// A policy as one row of action probabilities per state, for the page's map.
fn policy_rows(policy: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    policy
        .row_iter()
        .map(|row| row.iter().copied().collect())
        .collect()
}

/// GAE(lambda) for lambda in 0, 0.5, 0.8, 0.9, 0.95, 0.99, 1 and the k-step estimates for
/// k = 1, 2, 4, 8, 16, 32 of the uniform policy's advantages, with a value estimate off by
/// `value_bias` and `value_noise`.
fn gae_bias(layout: &GridLayout, params: &ParamValues, seed: u64) -> Result<Value, String> {
    let policy = layout.model().uniform_policy();
    let error = gae_bias::ValueError {
        bias: params.get("value_bias"),
        noise: params.get("value_noise"),
    };
    let setting = (params.usize("rollouts"), params.usize("horizon"));
    let grids: (&[f64], &[usize]) = (
        &[0.0, 0.5, 0.8, 0.9, 0.95, 0.99, 1.0],
        &[1, 2, 4, 8, 16, 32],
    );
    let mut rng = crate::seeded_rng(seed);
    let sweep = gae_bias::sweep(
        layout,
        &policy,
        params.get("gamma"),
        error,
        setting,
        grids,
        &mut rng,
    )
    .map_err(|e| e.to_string())?;
    let lambdas: Vec<Value> = sweep
        .lambdas
        .iter()
        .map(|(l, r)| json!({ "lambda": l, "error": r }))
        .collect();
    let n_steps: Vec<Value> = sweep
        .n_steps
        .iter()
        .map(|(k, r)| json!({ "k": k, "error": r }))
        .collect();
    Ok(json!({ "lambdas": lambdas, "n_steps": n_steps }))
}

/// pi uniform, pi' = (1 - mix) pi + mix optimal: the weights over horizons and the exact mean KL.
fn importance(mdp: &TabularMdp, params: &ParamValues, seed: u64) -> Result<Value, String> {
    let gamma = params.get("gamma");
    let behaviour = mdp.uniform_policy();
    // Policy iteration: a few exact evaluations, where value iteration needs hundreds of sweeps.
    let optimal = policy_iteration(mdp, gamma, 1_000)
        .map_err(|e| e.to_string())?
        .policy;
    let target = importance_sampling::mixture(&behaviour, &optimal, params.get("mix"));
    let mean_kl = surrogate::Baseline::new(mdp, behaviour.clone(), gamma)
        .and_then(|baseline| baseline.compare(&target))
        .map_err(|e| e.to_string())?
        .mean_kl;
    let mut rng = crate::seeded_rng(seed);
    let horizons = importance_sampling::horizon_sweep(
        mdp,
        &behaviour,
        &target,
        gamma,
        params.usize("horizon"),
        params.usize("samples"),
        &mut rng,
    );
    Ok(json!({ "mean_kl": mean_kl, "target_policy": policy_rows(&target), "horizons": horizons }))
}

/// The curves for A = +1 and -1, and the ratios real PPO-Clip updates on CartPole left after
/// the first and the last update.
fn clip(params: &ParamValues, seed: u64) -> Result<Value, String> {
    let eps = params.get("clip_eps");
    let mut ppo = Algorithm::PpoClip.default_params();
    ppo.set("clip_eps", eps).map_err(|e| e.to_string())?;
    let mut trainer = PolicyGradient::new(Algorithm::PpoClip, ppo, CartPole::default(), seed);
    let updates = params.usize("updates");
    let mut histograms = Vec::new();
    for update in 1..=updates {
        trainer.step().map_err(|e| e.to_string())?;
        if update == 1 || update == updates {
            let ratios = trainer.last_rollout_ratios();
            let histogram = clipped_objective::ratio_histogram(&ratios, eps, 40);
            histograms.push(json!({ "update": update, "histogram": histogram }));
        }
    }
    let curves = json!({
        "positive": clipped_objective::curve(1.0, eps, 101),
        "negative": clipped_objective::curve(-1.0, eps, 101),
    });
    Ok(json!({ "clip_eps": eps, "curves": curves, "ratios": histograms }))
}
