//! The parameters of each policy-gradient algorithm: one list that the command line, the web
//! forms and validation share. Live parameters may change between updates.

use crate::params::{ParamSpec, ParamValues};
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// REINFORCE with a learned baseline: one gradient step per batch.
    Vpg,
    /// PPO with the clipped surrogate objective.
    PpoClip,
    /// PPO with a KL penalty, fixed or adapted between updates.
    PpoKl,
    /// Natural gradient by conjugate gradient, a KL-limited step and a line search.
    Trpo,
}

impl Algorithm {
    pub const ALL: [Algorithm; 4] = [
        Algorithm::Vpg,
        Algorithm::PpoClip,
        Algorithm::PpoKl,
        Algorithm::Trpo,
    ];

    pub const fn name(self) -> &'static str {
        match self {
            Algorithm::Vpg => "vpg",
            Algorithm::PpoClip => "ppo-clip",
            Algorithm::PpoKl => "ppo-kl",
            Algorithm::Trpo => "trpo",
        }
    }

    /// Its name as the lecture writes it.
    pub fn title(self) -> &'static str {
        match self {
            Algorithm::Vpg => "VPG",
            Algorithm::PpoClip => "PPO-Clip",
            Algorithm::PpoKl => "PPO-KL",
            Algorithm::Trpo => "TRPO",
        }
    }

    pub fn schema(self) -> Vec<ParamSpec> {
        let mut schema = common();
        schema.extend(match self {
            Algorithm::Vpg => {
                vec![ParamSpec::integer(
                "policy_epochs",
                1.0,
                1.0,
                100.0,
                "policy steps per rollout: more than 1 reuses the batch with no trust region",
            )
            .live()]
            }
            Algorithm::PpoClip => vec![
                ParamSpec::float(
                    "clip_eps",
                    0.2,
                    0.0,
                    1.0,
                    "clip range epsilon: how far the ratio may move from 1",
                )
                .live()
                .also_known_as(&["clip_range"]),
                ParamSpec::flag("anneal_clip", false, "anneal the clip range linearly to 0"),
                ParamSpec::flag(
                    "clip_vloss",
                    false,
                    "clip the value update around the old value with the same epsilon",
                ),
                ParamSpec::float(
                    "target_kl",
                    0.0,
                    0.0,
                    1.0,
                    "stop an update's epochs early when approx. KL exceeds 1.5x this (0 = off)",
                )
                .live(),
            ],
            Algorithm::PpoKl => vec![
                ParamSpec::float("beta", 1.0, 0.0, 100.0, "KL penalty coefficient beta").live(),
                ParamSpec::flag(
                    "adaptive_beta",
                    true,
                    "halve beta if KL < d_targ/1.5, double it if KL > 1.5 d_targ",
                )
                .live(),
                ParamSpec::float(
                    "d_targ",
                    0.01,
                    1e-5,
                    1.0,
                    "target KL per update for adaptive beta",
                )
                .live(),
            ],
            Algorithm::Trpo => vec![
                ParamSpec::float(
                    "max_kl",
                    0.01,
                    1e-5,
                    1.0,
                    "trust region size delta: the KL limit of one step",
                )
                .live(),
                ParamSpec::integer(
                    "cg_iters",
                    10.0,
                    1.0,
                    100.0,
                    "conjugate gradient iterations",
                ),
                ParamSpec::float(
                    "cg_damping",
                    0.1,
                    0.0,
                    10.0,
                    "damping added to the Fisher matrix",
                ),
                ParamSpec::float(
                    "line_search_shrink",
                    0.8,
                    0.1,
                    0.99,
                    "backtracking factor of the line search",
                ),
                ParamSpec::integer(
                    "line_search_steps",
                    10.0,
                    1.0,
                    50.0,
                    "backtracking steps before the step is rejected",
                ),
            ],
        });
        for spec in schema.iter_mut() {
            if spec.name == "epochs" && matches!(self, Algorithm::Vpg | Algorithm::Trpo) {
                // One policy step per batch: the epochs and minibatches only fit the value function.
                spec.help = "value-function epochs per update";
            }
            if spec.name == "num_steps" && self == Algorithm::Trpo {
                // One natural-gradient step per rollout wants a larger batch than PPO's epochs do.
                *spec = spec.with_default(128.0);
            }
        }
        schema
    }

    pub fn default_params(self) -> ParamValues {
        ParamValues::defaults(self.schema())
    }

    /// The same parameters with the gridworld's defaults: a tabular softmax policy (no hidden
    /// layer over one-hot states), longer rollouts, fewer epochs, raw advantages and a small
    /// entropy bonus. Sparse rewards make normalised advantages mostly noise, and 20 epochs of
    /// that noise collapse the policy before it ever finds the goal.
    pub fn gridworld_schema(self) -> Vec<ParamSpec> {
        self.schema()
            .into_iter()
            .map(|spec| {
                match GRIDWORLD_DEFAULTS
                    .iter()
                    .find(|(name, _)| *name == spec.name)
                {
                    Some(&(_, default)) => spec.with_default(default),
                    None => spec,
                }
            })
            .collect()
    }
}

/// The defaults that differ on a gridworld.
const GRIDWORLD_DEFAULTS: [(&str, f64); 9] = [
    ("hidden_layers", 0.0),
    ("learning_rate", 0.03),
    ("gae_lambda", 0.95),
    // Explore early (a maze's goal is found by wandering), act greedily by the end.
    ("ent_coef", 0.005),
    ("anneal_ent", 1.0),
    ("num_steps", 128.0),
    ("epochs", 4.0),
    ("norm_adv", 0.0),
    ("total_steps", 300_000.0),
];

impl std::str::FromStr for Algorithm {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Algorithm::ALL
            .into_iter()
            .find(|a| a.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown algorithm '{s}' ({})",
                    Algorithm::ALL.map(|a| a.name()).join(", ")
                )
            })
    }
}

fn common() -> Vec<ParamSpec> {
    vec![
        ParamSpec::integer(
            "num_envs",
            8.0,
            1.0,
            256.0,
            "environments stepped in parallel",
        ),
        ParamSpec::integer(
            "num_steps",
            32.0,
            1.0,
            4096.0,
            "steps per environment in each rollout",
        )
        .also_known_as(&["n_steps"]),
        ParamSpec::integer(
            "total_steps",
            100_000.0,
            1.0,
            1e9,
            "environment steps of the whole run (for annealing)",
        ),
        ParamSpec::float("gamma", 0.98, 0.0, 1.0, "discount factor gamma").live(),
        ParamSpec::float(
            "gae_lambda",
            0.8,
            0.0,
            1.0,
            "GAE lambda: 0 is the TD residual, 1 the Monte Carlo advantage",
        )
        .live(),
        ParamSpec::float("learning_rate", 1e-3, 0.0, 1.0, "Adam learning rate").live(),
        ParamSpec::flag("anneal_lr", true, "anneal the learning rate linearly to 0"),
        ParamSpec::float("adam_eps", 1e-5, 1e-10, 1e-2, "Adam epsilon"),
        ParamSpec::integer("epochs", 20.0, 1.0, 100.0, "passes over each rollout")
            .live()
            .also_known_as(&["n_epochs"]),
        ParamSpec::integer(
            "minibatch_size",
            256.0,
            1.0,
            65_536.0,
            "samples per gradient step",
        )
        .also_known_as(&["batch_size"]),
        ParamSpec::float("ent_coef", 0.0, 0.0, 1.0, "entropy bonus coefficient").live(),
        ParamSpec::flag(
            "anneal_ent",
            false,
            "anneal the entropy coefficient linearly to 0",
        ),
        ParamSpec::float("vf_coef", 0.5, 0.0, 10.0, "value loss coefficient"),
        ParamSpec::float(
            "max_grad_norm",
            0.5,
            0.0,
            100.0,
            "global gradient-norm clip (0 = off)",
        )
        .live(),
        ParamSpec::flag("norm_adv", true, "normalise advantages in each minibatch"),
        ParamSpec::integer(
            "hidden_layers",
            2.0,
            0.0,
            4.0,
            "hidden layers of the policy and value MLPs (0 = linear)",
        ),
        ParamSpec::integer("hidden_size", 64.0, 1.0, 1024.0, "units per hidden layer"),
        ParamSpec::flag("relu", false, "ReLU instead of tanh activations"),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Stable-Baselines3's PPO arguments (and rl-zoo's hyperparameter files), each answered by
    /// the parameter it means.
    #[test]
    fn stable_baselines3_names_answer_for_the_parameters_they_mean() {
        let sb3 = [
            ("n_steps", "num_steps"),
            ("batch_size", "minibatch_size"),
            ("n_epochs", "epochs"),
            ("clip_range", "clip_eps"),
            ("ent_coef", "ent_coef"),
            ("vf_coef", "vf_coef"),
            ("gae_lambda", "gae_lambda"),
            ("learning_rate", "learning_rate"),
            ("max_grad_norm", "max_grad_norm"),
        ];
        let mut params = crate::params::ParamValues::defaults(Algorithm::PpoClip.schema());
        for (theirs, ours) in sb3 {
            assert_eq!(params.spec(theirs).unwrap().name, ours);
        }
        params.set("n_steps", 64.0).unwrap();
        assert_eq!(params.get("num_steps"), 64.0);
        let twice = params.set_all([("num_steps", 32.0), ("n_steps", 16.0)]);
        assert!(
            matches!(&twice, Err((name, _, crate::params::ParamError::GivenTwice { name: "num_steps", .. })) if name == "n_steps"),
            "{twice:?}"
        );
    }

    #[test]
    fn every_algorithm_has_a_valid_schema_with_unique_names() {
        for algorithm in Algorithm::ALL {
            let gridworld = algorithm.gridworld_schema();
            assert!(
                gridworld
                    .iter()
                    .all(|spec| spec.check(spec.default).is_ok())
            );
            let overridden = GRIDWORLD_DEFAULTS
                .iter()
                .filter(|(name, _)| gridworld.iter().any(|s| s.name == *name))
                .count();
            assert_eq!(overridden, GRIDWORLD_DEFAULTS.len(), "{}", algorithm.name());
            let schema = algorithm.schema();
            for spec in &schema {
                assert!(
                    spec.check(spec.default).is_ok(),
                    "{} default of {}",
                    algorithm.name(),
                    spec.name
                );
                assert_eq!(
                    schema.iter().filter(|s| s.name == spec.name).count(),
                    1,
                    "{}",
                    spec.name
                );
            }
            assert_eq!(algorithm.name().parse::<Algorithm>(), Ok(algorithm));
        }
        assert!(
            "ppo"
                .parse::<Algorithm>()
                .unwrap_err()
                .contains("vpg, ppo-clip, ppo-kl, trpo")
        );
    }
}
