//! The surrogate objective and the monotonic-improvement bound, exactly.
//!
//! For a policy pi and a candidate pi', with discounted visits rho^pi(s) = sum_t gamma^t
//! P(s_t = s) (so d^pi = (1 - gamma) rho^pi):
//! - the true improvement J(pi') - J(pi), from the start distribution;
//! - the surrogate L_pi(pi') = 1/(1-gamma) E_{s~d^pi, a~pi}[pi'(a|s)/pi(a|s) A^pi(s,a)]
//!   = sum_s rho^pi(s) sum_a pi'(a|s) A^pi(s,a), which is 0 at pi' = pi;
//! - the mean KL E_{s~d^pi} KL(pi' || pi)[s];
//! - the lower bound of Achiam et al. 2017 (Constrained Policy Optimization, Corollary 1 with
//!   Pinsker's inequality and Jensen's): J(pi') - J(pi) >= L_pi(pi') - C sqrt(mean KL), with
//!   C = sqrt(2) gamma eps / (1 - gamma)^2 and eps = max_s |E_{a~pi'} A^pi(s,a)|.
//!
//! Terminal states are absorbing whatever the action, so no policy changes what happens there:
//! the KL average and eps run over the other states, weighted by d^pi.

use crate::env::gridworld::Gridworld;
use crate::params::ParamValues;
use crate::pg::schema::Algorithm;
use crate::pg::trainer::PolicyGradient;
use crate::tabular::mdp::TabularMdp;
use crate::tabular::policy_evaluation::{
    SolveError, advantages_from_values, discounted_visits, evaluate,
};
use nalgebra::DMatrix;
use serde::Serialize;

/// One candidate pi' against pi.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Comparison {
    pub improvement: f64,
    pub surrogate: f64,
    pub mean_kl: f64,
    pub bound: f64,
    /// C of the bound, for showing it: not part of the command line's candidate records.
    #[serde(skip)]
    pub penalty: f64,
}

/// A point of the default path pi_alpha = (1 - alpha) pi + alpha g.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Candidate {
    pub alpha: f64,
    #[serde(flatten)]
    pub comparison: Comparison,
}

/// One update of a trainer, pi_k to pi_k+1, measured against pi_k: the theorem is about each
/// step, which is how TRPO and PPO chain it into monotonic improvement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrainerStep {
    pub update: usize,
    #[serde(flatten)]
    pub comparison: Comparison,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SurrogateError {
    #[error(
        "the improvement bound needs gamma < 1 (its constant has (1 - gamma)^2 below), got {0}"
    )]
    Gamma(f64),
    #[error(transparent)]
    Solve(#[from] SolveError),
}

/// pi and what every candidate is measured against: its values, advantages and visits.
pub struct Baseline<'a> {
    mdp: &'a TabularMdp,
    policy: DMatrix<f64>,
    gamma: f64,
    objective: f64,
    advantages: DMatrix<f64>,
    visits: nalgebra::DVector<f64>,
}

impl<'a> Baseline<'a> {
    pub fn new(
        mdp: &'a TabularMdp,
        policy: DMatrix<f64>,
        gamma: f64,
    ) -> Result<Self, SurrogateError> {
        if !(0.0..1.0).contains(&gamma) {
            return Err(SurrogateError::Gamma(gamma));
        }
        let values = evaluate(mdp, &policy, gamma)?;
        Ok(Baseline {
            objective: mdp.start.dot(&values),
            advantages: advantages_from_values(mdp, &values, gamma),
            visits: discounted_visits(mdp, &policy, gamma)?,
            mdp,
            policy,
            gamma,
        })
    }

    pub fn advantages(&self) -> &DMatrix<f64> {
        &self.advantages
    }

    /// J(pi) from the start distribution.
    pub fn objective(&self) -> f64 {
        self.objective
    }

    /// L_pi(pi') = sum_s rho^pi(s) sum_a pi'(a|s) A^pi(s,a).
    pub fn surrogate(&self, candidate: &DMatrix<f64>) -> f64 {
        (0..self.mdp.n_states())
            .map(|s| self.visits[s] * self.expected_advantage(candidate, s))
            .sum()
    }

    /// E_{a~pi'} A^pi(s, a).
    fn expected_advantage(&self, candidate: &DMatrix<f64>, s: usize) -> f64 {
        (0..self.mdp.n_actions())
            .map(|a| candidate[(s, a)] * self.advantages[(s, a)])
            .sum()
    }

    pub fn compare(&self, candidate: &DMatrix<f64>) -> Result<Comparison, SurrogateError> {
        let gamma = self.gamma;
        let improvement =
            self.mdp.start.dot(&evaluate(self.mdp, candidate, gamma)?) - self.objective;
        let surrogate = self.surrogate(candidate);
        let live = (0..self.mdp.n_states()).filter(|&s| !self.mdp.terminal[s]);
        let (mut mean_kl, mut eps) = (0.0, 0.0f64);
        for s in live {
            mean_kl += (1.0 - gamma) * self.visits[s] * state_kl(candidate, &self.policy, s);
            eps = eps.max(self.expected_advantage(candidate, s).abs());
        }
        let c = 2f64.sqrt() * gamma * eps / (1.0 - gamma).powi(2);
        Ok(Comparison {
            improvement,
            surrogate,
            mean_kl,
            bound: surrogate - c * mean_kl.sqrt(),
            penalty: c,
        })
    }
}

/// KL(p || q) between two policies' action distributions in state s.
fn state_kl(p: &DMatrix<f64>, q: &DMatrix<f64>, s: usize) -> f64 {
    (0..p.ncols())
        .filter(|&a| p[(s, a)] > 0.0)
        .map(|a| p[(s, a)] * (p[(s, a)] / q[(s, a)]).ln())
        .sum()
}

/// The default path of the lab and of `policylab theory surrogate`: pi uniform, g greedy in
/// A^pi (ties to the first action of up, right, down, left), pi_alpha = (1 - alpha) pi + alpha g
/// for each alpha. Every step along it improves on pi.
pub fn default_path(
    mdp: &TabularMdp,
    gamma: f64,
    alphas: &[f64],
) -> Result<Vec<Candidate>, SurrogateError> {
    path_toward(mdp, gamma, alphas, |advantages| {
        TabularMdp::greedy_policy(advantages)
    })
}

/// The same path toward the anti-greedy policy, the worst action by A^pi in every state: the
/// improvement is negative, and the bound must lie below it still.
pub fn worse_path(
    mdp: &TabularMdp,
    gamma: f64,
    alphas: &[f64],
) -> Result<Vec<Candidate>, SurrogateError> {
    path_toward(mdp, gamma, alphas, |advantages| {
        TabularMdp::greedy_policy(&-advantages)
    })
}

/// pi_alpha = (1 - alpha) pi + alpha g from the uniform pi, g = `target(A^pi)`.
fn path_toward(
    mdp: &TabularMdp,
    gamma: f64,
    alphas: &[f64],
    target: impl Fn(&DMatrix<f64>) -> DMatrix<f64>,
) -> Result<Vec<Candidate>, SurrogateError> {
    let baseline = Baseline::new(mdp, mdp.uniform_policy(), gamma)?;
    let goal = target(baseline.advantages());
    alphas
        .iter()
        .map(|&alpha| {
            let candidate = &baseline.policy * (1.0 - alpha) + &goal * alpha;
            Ok(Candidate {
                alpha,
                comparison: baseline.compare(&candidate)?,
            })
        })
        .collect()
}

/// The path's policies, for drawing on the map: pi_alpha for each alpha, and V^pi.
pub fn path_policies(
    mdp: &TabularMdp,
    gamma: f64,
    alphas: &[f64],
) -> Result<(Vec<DMatrix<f64>>, nalgebra::DVector<f64>), SurrogateError> {
    let uniform = mdp.uniform_policy();
    let values = evaluate(mdp, &uniform, gamma)?;
    let greedy = TabularMdp::greedy_policy(&advantages_from_values(mdp, &values, gamma));
    let policies = alphas
        .iter()
        .map(|&alpha| &uniform * (1.0 - alpha) + &greedy * alpha)
        .collect();
    Ok((policies, values))
}

/// `updates` updates of a trust-region trainer on the map, with its gridworld defaults and this
/// gamma, each measured against the policy it started from.
pub fn trainer_steps(
    grid: &Gridworld,
    algorithm: Algorithm,
    gamma: f64,
    updates: usize,
    seed: u64,
) -> Result<Vec<TrainerStep>, String> {
    let mdp = grid.layout().model();
    let mut params = ParamValues::defaults(algorithm.gridworld_schema());
    params.set("gamma", gamma).map_err(|e| e.to_string())?;
    let mut trainer = PolicyGradient::new(algorithm, params, grid.clone(), seed);
    let mut before = trainer.policy_table();
    (1..=updates)
        .map(|update| {
            trainer.step().map_err(|e| e.to_string())?;
            let after = trainer.policy_table();
            let baseline = Baseline::new(&mdp, before.clone(), gamma).map_err(|e| e.to_string())?;
            let comparison = baseline.compare(&after).map_err(|e| e.to_string())?;
            before = after;
            Ok(TrainerStep { update, comparison })
        })
        .collect()
}

/// alpha = 0, 0.1, ..., 1.
pub fn tenths() -> Vec<f64> {
    (0..=10).map(|i| f64::from(i) / 10.0).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::{GridLayout, GridMap};
    use crate::env::maps;
    use crate::seeded_rng;
    use rand::Rng as _;

    fn model(text_or_name: &str) -> TabularMdp {
        let map =
            maps::named(text_or_name).unwrap_or_else(|| GridMap::parse(text_or_name).unwrap());
        GridLayout::new(map).model()
    }

    const SLIPPERY: &str = "slip = 0.2\nstep_reward = -0.04\nS...\n.#.X\n...G\n";

    #[test]
    fn the_surrogate_of_pi_itself_is_zero() {
        for map in ["small", "cliff", SLIPPERY] {
            let mdp = model(map);
            let path = default_path(&mdp, 0.9, &[0.0]).unwrap();
            let at_pi = path[0].comparison;
            assert!(at_pi.surrogate.abs() < 1e-12, "{map}: {at_pi:?}");
            assert!(at_pi.improvement.abs() < 1e-12 && at_pi.mean_kl.abs() < 1e-12);
        }
    }

    #[test]
    fn every_ppo_and_trpo_step_improves_by_at_least_the_bound() {
        let slippery = GridMap::parse(SLIPPERY).unwrap();
        for map in [maps::named("small").unwrap(), slippery] {
            let grid = Gridworld::new(map, crate::env::gridworld::Features::OneHot);
            for algorithm in [Algorithm::PpoClip, Algorithm::Trpo] {
                let steps = trainer_steps(&grid, algorithm, 0.9, 12, 0).unwrap();
                let learned: f64 = steps.iter().map(|s| s.comparison.improvement).sum();
                assert!(learned > 1e-3, "{}: {steps:?}", algorithm.name());
                for step in &steps {
                    let c = step.comparison;
                    assert!(
                        c.mean_kl > 0.0 && c.improvement >= c.bound - 1e-9,
                        "{step:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_bound_holds_for_every_candidate_on_several_maps_and_gammas() {
        for map in ["small", "cliff", "two_goals", SLIPPERY] {
            for gamma in [0.5, 0.9, 0.99] {
                let mdp = model(map);
                for candidate in default_path(&mdp, gamma, &tenths()).unwrap() {
                    let c = candidate.comparison;
                    assert!(
                        c.improvement >= c.bound - 1e-9,
                        "{map}, gamma {gamma}, alpha {}: {c:?}",
                        candidate.alpha
                    );
                }
            }
        }
    }

    /// A one-step bandit worked out by hand: from the start, action 0 pays 1 and action 1
    /// pays 0, and either ends the episode. With pi uniform and gamma = 1/2: V = 1/2,
    /// A = (+1/2, -1/2), rho(start) = 1, d(start) = 1 - gamma = 1/2. For pi' = (p, 1 - p):
    /// L = J(pi') - J(pi) = p - 1/2, eps = |p - 1/2|, C = sqrt(2) gamma eps / (1 - gamma)^2
    /// = 2 sqrt(2) |p - 1/2|, and the mean KL is (1/2)(p ln 2p + (1 - p) ln 2(1 - p)).
    #[test]
    fn the_constant_and_the_mean_kl_are_those_of_a_bandit_worked_by_hand() {
        let mdp = TabularMdp {
            transition: crate::tabular::mdp::SparseTransitions::from_dense(&[
                DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 1.0]),
                DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 1.0]),
            ]),
            reward: DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 0.0]),
            start: nalgebra::DVector::from_vec(vec![1.0, 0.0]),
            terminal: vec![false, true],
        };
        let baseline = Baseline::new(&mdp, mdp.uniform_policy(), 0.5).unwrap();
        for p in [0.9, 0.1, 0.6] {
            let candidate = DMatrix::from_row_slice(2, 2, &[p, 1.0 - p, 0.5, 0.5]);
            let c = baseline.compare(&candidate).unwrap();
            let kl = 0.5 * (p * (2.0 * p).ln() + (1.0 - p) * (2.0 * (1.0 - p)).ln());
            let penalty = 2.0 * 2f64.sqrt() * (p - 0.5).abs();
            assert!((c.improvement - (p - 0.5)).abs() < 1e-12, "{p}: {c:?}");
            assert!((c.surrogate - (p - 0.5)).abs() < 1e-12, "{p}: {c:?}");
            assert!((c.mean_kl - kl).abs() < 1e-12, "{p}: {c:?}");
            assert!((c.penalty - penalty).abs() < 1e-12, "{p}: {c:?}");
            assert!((c.bound - (p - 0.5 - penalty * kl.sqrt())).abs() < 1e-12);
        }
    }

    /// Toward the anti-greedy policy every step makes pi worse, and the bound, which holds
    /// for every pi', lies below that loss too.
    #[test]
    fn toward_the_worst_actions_the_improvement_is_negative_and_the_bound_below_it() {
        for map in ["small", "cliff", "two_goals", SLIPPERY] {
            for gamma in [0.5, 0.9, 0.99] {
                let mdp = model(map);
                for candidate in worse_path(&mdp, gamma, &tenths()).unwrap().iter().skip(1) {
                    let c = candidate.comparison;
                    assert!(c.improvement < 0.0, "{map}, gamma {gamma}: {candidate:?}");
                    assert!(
                        c.bound <= c.improvement + 1e-9,
                        "{map}, gamma {gamma}, alpha {}: {c:?}",
                        candidate.alpha
                    );
                }
            }
        }
    }

    #[test]
    fn near_pi_the_surrogate_predicts_the_improvement_and_far_from_it_does_not() {
        let mdp = model(SLIPPERY);
        let path = default_path(&mdp, 0.9, &[0.01, 1.0]).unwrap();
        let (near, far) = (path[0].comparison, path[1].comparison);
        let relative = |c: Comparison| (c.surrogate - c.improvement).abs() / c.improvement.abs();
        assert!(relative(near) < 0.05, "first order near pi: {near:?}");
        assert!(
            relative(far) > 0.05,
            "the greedy step leaves the surrogate's reach: {far:?}"
        );
    }

    /// Softmax policy of per-state logits.
    fn softmax(logits: &DMatrix<f64>) -> DMatrix<f64> {
        let mut policy = logits.map(f64::exp);
        for mut row in policy.row_iter_mut() {
            let sum = row.sum();
            row /= sum;
        }
        policy
    }

    #[test]
    fn the_surrogates_gradient_at_pi_is_the_exact_policy_gradient() {
        let mdp = model(SLIPPERY);
        let gamma = 0.9;
        let mut rng = seeded_rng(7);
        let logits = DMatrix::from_fn(mdp.n_states(), mdp.n_actions(), |_, _| {
            rng.random_range(-1.0..1.0)
        });
        let policy = softmax(&logits);
        let baseline = Baseline::new(&mdp, policy.clone(), gamma).unwrap();
        let objective = |logits: &DMatrix<f64>| {
            mdp.start
                .dot(&evaluate(&mdp, &softmax(logits), gamma).unwrap())
        };
        let h = 1e-6;
        for s in (0..mdp.n_states()).filter(|&s| !mdp.terminal[s]) {
            for b in 0..mdp.n_actions() {
                let mut bumped = logits.clone();
                bumped[(s, b)] += h;
                let surrogate_plus = baseline.surrogate(&softmax(&bumped));
                bumped[(s, b)] -= 2.0 * h;
                let surrogate_minus = baseline.surrogate(&softmax(&bumped));
                let j_minus = objective(&bumped);
                bumped[(s, b)] += 2.0 * h;
                let j_plus = objective(&bumped);
                let d_surrogate = (surrogate_plus - surrogate_minus) / (2.0 * h);
                let d_objective = (j_plus - j_minus) / (2.0 * h);
                assert!(
                    (d_surrogate - d_objective).abs() < 1e-6 * (1.0 + d_objective.abs()),
                    "state {s}, action {b}: dL {d_surrogate} vs dJ {d_objective}"
                );
            }
        }
    }

    #[test]
    fn gamma_one_is_refused_by_name() {
        let error = default_path(&model("small"), 1.0, &[0.5])
            .map(|_| ())
            .unwrap_err();
        assert!(error.to_string().contains("gamma < 1"), "{error}");
    }
}
