//! Importance sampling over a horizon: reusing trajectories of a behaviour policy pi to judge a
//! target pi' needs the weight w_T = prod_{t<T} pi'(a_t|s_t) / pi(a_t|s_t), whose mean is 1
//! and whose variance grows with T, exponentially once pi' differs from pi. PPO's single-step
//! ratio r_t = pi'(a_t|s_t) / pi(a_t|s_t) avoids the product.
//!
//! Exactly, from the model: with n_0 = mu_0 and n_{t+1}(s') = sum_s n_t(s) sum_a
//! pi'(a|s)^2 / pi(a|s) P(s'|s, a), E_pi[w_T^2] = sum_s n_T(s) (terminal states keep their
//! mass: no action is taken there, so the weight stops changing). By sampling: N trajectories
//! of pi from the start distribution.

use super::draw;
use crate::Rng;
use crate::nn::categorical;
use crate::tabular::mdp::{Successors, TabularMdp};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// What a set of importance weights looks like.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WeightStats {
    pub mean: f64,
    pub variance: f64,
    pub log_variance: f64,
    /// (sum w)^2 / sum w^2: how many samples the weighted set is worth.
    pub effective_sample_size: f64,
    /// The share of the total weight held by the largest 1% of the samples.
    pub top_percent_share: f64,
}

impl WeightStats {
    pub fn of(weights: &[f64]) -> WeightStats {
        let n = weights.len() as f64;
        let mean = weights.iter().sum::<f64>() / n;
        let variance = weights.iter().map(|w| (w - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
        let sum_sq: f64 = weights.iter().map(|w| w * w).sum();
        let mut sorted = weights.to_vec();
        sorted.sort_by(|a, b| b.total_cmp(a));
        let top = (weights.len() / 100).max(1);
        WeightStats {
            mean,
            variance,
            log_variance: variance.ln(),
            effective_sample_size: (mean * n).powi(2) / sum_sq,
            top_percent_share: sorted[..top].iter().sum::<f64>() / (mean * n),
        }
    }
}

/// E_pi[w_t] and E_pi[w_t^2] for t = 1..=horizon, exactly from the model.
pub fn exact_weight_moments(
    mdp: &TabularMdp,
    behaviour: &DMatrix<f64>,
    target: &DMatrix<f64>,
    horizon: usize,
) -> Vec<(f64, f64)> {
    let mut first = mdp.start.clone();
    let mut second = mdp.start.clone();
    (0..horizon)
        .map(|_| {
            first = propagate(mdp, &first, |s, a| target[(s, a)]);
            second = propagate(mdp, &second, |s, a| {
                let p = behaviour[(s, a)];
                if p > 0.0 {
                    target[(s, a)].powi(2) / p
                } else {
                    0.0
                }
            });
            (first.sum(), second.sum())
        })
        .collect()
}

/// One step of sum_s mass(s) sum_a weight(s, a) P(.|s, a); terminal states keep their mass.
fn propagate(
    mdp: &TabularMdp,
    mass: &DVector<f64>,
    weight: impl Fn(usize, usize) -> f64,
) -> DVector<f64> {
    let n = mdp.n_states();
    let mut next = DVector::from_fn(n, |s, _| if mdp.terminal[s] { mass[s] } else { 0.0 });
    for s in (0..n).filter(|&s| !mdp.terminal[s] && mass[s] != 0.0) {
        for a in 0..mdp.n_actions() {
            let leaving = mass[s] * weight(s, a);
            for &(s2, p) in mdp.transition.successors(s, a) {
                next[s2] += leaving * p;
            }
        }
    }
    next
}

/// One sampled trajectory of the behaviour policy: the ratio of each step taken, and its
/// reward. It stops early at a terminal state.
pub struct Trajectory {
    pub ratios: Vec<f64>,
    pub rewards: Vec<f64>,
}

pub fn sample_trajectory(
    mdp: &TabularMdp,
    successors: &Successors,
    behaviour: &DMatrix<f64>,
    target: &DMatrix<f64>,
    horizon: usize,
    rng: &mut Rng,
) -> Trajectory {
    let mut state = draw(mdp.start.iter(), rng);
    let mut trajectory = Trajectory {
        ratios: Vec::new(),
        rewards: Vec::new(),
    };
    for _ in 0..horizon {
        if mdp.terminal[state] {
            break;
        }
        let log_probs: Vec<f64> = behaviour.row(state).iter().map(|p| p.ln()).collect();
        let action = categorical::sample(&log_probs, rng);
        trajectory
            .ratios
            .push(target[(state, action)] / behaviour[(state, action)]);
        trajectory.rewards.push(mdp.reward[(state, action)]);
        state = successors.sample(state, action, rng);
    }
    trajectory
}

/// The figures at one horizon T.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HorizonReport {
    pub horizon: usize,
    pub exact_variance: f64,
    /// w_T = prod of the ratios up to T.
    pub trajectory: WeightStats,
    /// PPO's single-step ratio r_t, pooled over the steps up to T.
    pub single_step: WeightStats,
    /// The T-step discounted return of pi': exact, and estimated by trajectory and
    /// per-decision importance sampling (mean over the samples).
    pub exact_return: f64,
    pub trajectory_estimate: Estimate,
    pub per_decision_estimate: Estimate,
}

/// A sampled estimate: the mean over the samples and its standard error.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    pub mean: f64,
    pub standard_error: f64,
}

impl Estimate {
    fn of(values: &[f64]) -> Estimate {
        let stats = WeightStats::of(values);
        Estimate {
            mean: stats.mean,
            standard_error: (stats.variance / values.len() as f64).sqrt(),
        }
    }
}

/// The T-step discounted returns sum_{t<T} gamma^t r_t of `policy`, exactly, for T = 1..=horizon.
pub fn exact_truncated_returns(
    mdp: &TabularMdp,
    policy: &DMatrix<f64>,
    gamma: f64,
    horizon: usize,
) -> Vec<f64> {
    let expected_reward = mdp.policy_reward(policy);
    let (mut mass, mut total, mut discount) = (mdp.start.clone(), 0.0, 1.0);
    (0..horizon)
        .map(|_| {
            let reward: f64 = (0..mdp.n_states())
                .filter(|&s| !mdp.terminal[s])
                .map(|s| mass[s] * expected_reward[s])
                .sum();
            total += discount * reward;
            discount *= gamma;
            mass = propagate(mdp, &mass, |s, a| policy[(s, a)]);
            total
        })
        .collect()
}

/// Samples `samples` trajectories of pi and reports every horizon 1..=max_horizon.
pub fn horizon_sweep(
    mdp: &TabularMdp,
    behaviour: &DMatrix<f64>,
    target: &DMatrix<f64>,
    gamma: f64,
    max_horizon: usize,
    samples: usize,
    rng: &mut Rng,
) -> Vec<HorizonReport> {
    let successors = Successors::of(mdp);
    let trajectories: Vec<Trajectory> = (0..samples)
        .map(|_| sample_trajectory(mdp, &successors, behaviour, target, max_horizon, rng))
        .collect();
    let moments = exact_weight_moments(mdp, behaviour, target, max_horizon);
    let exact_returns = exact_truncated_returns(mdp, target, gamma, max_horizon);
    (1..=max_horizon)
        .map(|horizon| {
            let mut weights = Vec::with_capacity(samples);
            let mut single = Vec::new();
            let (mut by_trajectory, mut by_decision) = (Vec::new(), Vec::new());
            for trajectory in &trajectories {
                let steps = trajectory.ratios.len().min(horizon);
                let (mut weight, mut discounted, mut per_decision) = (1.0, 0.0, 0.0);
                for t in 0..steps {
                    weight *= trajectory.ratios[t];
                    let reward = gamma.powi(t as i32) * trajectory.rewards[t];
                    discounted += reward;
                    // Per-decision: each reward weighted only by the ratios before and at it.
                    per_decision += weight * reward;
                }
                weights.push(weight);
                single.extend_from_slice(&trajectory.ratios[..steps]);
                by_trajectory.push(weight * discounted);
                by_decision.push(per_decision);
            }
            let (mean, second) = moments[horizon - 1];
            HorizonReport {
                horizon,
                exact_variance: second - mean * mean,
                trajectory: WeightStats::of(&weights),
                single_step: WeightStats::of(if single.is_empty() { &[1.0] } else { &single }),
                exact_return: exact_returns[horizon - 1],
                trajectory_estimate: Estimate::of(&by_trajectory),
                per_decision_estimate: Estimate::of(&by_decision),
            }
        })
        .collect()
}

/// The target of the lab: (1 - mix) pi + mix g, for g another policy (the optimal one).
pub fn mixture(behaviour: &DMatrix<f64>, other: &DMatrix<f64>, mix: f64) -> DMatrix<f64> {
    behaviour * (1.0 - mix) + other * mix
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::{GridLayout, GridMap};
    use crate::seeded_rng;
    use crate::tabular::value_iteration::value_iteration;

    fn setting(text: &str) -> (TabularMdp, DMatrix<f64>, DMatrix<f64>) {
        let mdp = GridLayout::new(GridMap::parse(text).unwrap()).model();
        let uniform = mdp.uniform_policy();
        let optimal = value_iteration(&mdp, 0.9, 1e-10, 10_000).unwrap().policy;
        (mdp, uniform, optimal)
    }

    const ROOM: &str = "slip = 0.1\nstep_reward = -0.1\nS..\n.#.\n..G\n";

    /// E[w_T] and E[w_T^2] by enumerating every action sequence and every outcome.
    fn enumerate(
        mdp: &TabularMdp,
        pi: &DMatrix<f64>,
        target: &DMatrix<f64>,
        state: usize,
        steps: usize,
    ) -> (f64, f64) {
        if steps == 0 || mdp.terminal[state] {
            return (1.0, 1.0);
        }
        let (mut first, mut second) = (0.0, 0.0);
        for a in 0..mdp.n_actions() {
            let ratio = target[(state, a)] / pi[(state, a)];
            for &(next, p_next) in mdp.transition.successors(state, a) {
                let p = pi[(state, a)] * p_next;
                if p > 0.0 {
                    let (f, s) = enumerate(mdp, pi, target, next, steps - 1);
                    first += p * ratio * f;
                    second += p * ratio * ratio * s;
                }
            }
        }
        (first, second)
    }

    #[test]
    fn the_weight_has_mean_one_at_every_horizon_and_its_variance_grows() {
        let (mdp, uniform, optimal) = setting(ROOM);
        let target = mixture(&uniform, &optimal, 0.5);
        let moments = exact_weight_moments(&mdp, &uniform, &target, 5);
        let start = (0..mdp.n_states()).find(|&s| mdp.start[s] == 1.0).unwrap();
        for (t, &(mean, second)) in moments.iter().enumerate() {
            let (enumerated_mean, enumerated_second) =
                enumerate(&mdp, &uniform, &target, start, t + 1);
            assert!(
                (mean - 1.0).abs() < 1e-12 && (enumerated_mean - 1.0).abs() < 1e-12,
                "T = {}: {mean}",
                t + 1
            );
            assert!(
                (second - enumerated_second).abs() < 1e-10,
                "T = {}: {second} vs {enumerated_second}",
                t + 1
            );
        }
        let variances: Vec<f64> = moments.iter().map(|(m, s)| s - m * m).collect();
        assert!(variances.windows(2).all(|w| w[1] > w[0]), "{variances:?}");
        let same = exact_weight_moments(&mdp, &uniform, &uniform, 5);
        assert!(
            same.iter()
                .all(|&(m, s)| (m - 1.0).abs() < 1e-12 && (s - 1.0).abs() < 1e-12)
        );
    }

    #[test]
    fn sampled_weights_and_estimates_lie_within_their_confidence_bounds() {
        let (mdp, uniform, optimal) = setting(ROOM);
        let target = mixture(&uniform, &optimal, 0.3);
        let samples = 20_000;
        let reports = horizon_sweep(&mdp, &uniform, &target, 0.9, 6, samples, &mut seeded_rng(3));
        for report in &reports {
            // Four standard errors of the mean, from the exact variance.
            let bound = 4.0 * (report.exact_variance / samples as f64).sqrt();
            assert!(
                (report.trajectory.mean - 1.0).abs() <= bound + 1e-12,
                "{report:?}"
            );
            assert!(report.trajectory.effective_sample_size <= samples as f64 + 1e-6);
            // Both estimators are unbiased: within four of their standard errors of the truth.
            for estimate in [report.per_decision_estimate, report.trajectory_estimate] {
                let miss = (estimate.mean - report.exact_return).abs();
                assert!(miss <= 4.0 * estimate.standard_error + 1e-12, "{report:?}");
            }
        }
        let first = reports.first().unwrap().trajectory.effective_sample_size;
        let last = reports.last().unwrap().trajectory.effective_sample_size;
        assert!(
            last < first,
            "longer horizons leave fewer effective samples: {first} -> {last}"
        );
    }
}
