//! GAE's bias and variance against the exact advantage (Schulman et al. 2016).
//!
//! A fixed policy pi on a gridworld; its exact V^pi and Q^pi from the model; a value estimate
//! V_hat = V^pi + bias + noise xi_s (xi_s ~ N(0, 1), drawn once per state). From sampled
//! rollouts of length T, each visited (s_t, a_t) gets
//! - GAE(lambda): sum_l (gamma lambda)^l delta_{t+l}, delta_t = r_t + gamma V_hat(s_{t+1}) - V_hat(s_t),
//!   truncated at the rollout's end, where the last delta bootstraps V_hat(s_T);
//! - the k-step estimate sum_{l<k} gamma^l r_{t+l} + gamma^k V_hat(s_{t+k}) - V_hat(s_t).
//!
//! The error of an estimate is measured against Q^pi(s_t, a_t) - V_hat(s_t): the advantage
//! relative to the baseline the estimate subtracts, whose policy gradient is the true one (a
//! state's baseline adds nothing to it in expectation). With V_hat = V^pi that is A^pi. Bias^2,
//! variance and their sum, the mean squared error, are averaged over the visited pairs.

use super::draw;
use crate::Rng;
use crate::env::gridworld::GridLayout;
use crate::nn::categorical;
use crate::tabular::mdp::TabularMdp;
use crate::tabular::policy_evaluation::{SolveError, evaluate};
use nalgebra::{DMatrix, DVector};
use rand::Rng as _;
use rand_distr::{Distribution, StandardNormal};
use serde::Serialize;

/// How good the value estimate is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValueError {
    pub bias: f64,
    pub noise: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ErrorReport {
    pub bias_squared: f64,
    pub variance: f64,
    pub mse: f64,
    /// The mean error over all samples, and its standard error.
    pub mean_error: f64,
    pub standard_error: f64,
}

/// One sampled step: state, action, the reward it paid and where it went.
#[derive(Debug, Clone, Copy)]
struct Step {
    state: usize,
    action: usize,
    reward: f64,
    next: usize,
}

/// A rollout of at most `horizon` steps from the start distribution; it stops at a terminal.
fn rollout(
    layout: &GridLayout,
    mdp: &TabularMdp,
    policy: &DMatrix<f64>,
    horizon: usize,
    rng: &mut Rng,
) -> Vec<Step> {
    let mut state = draw(mdp.start.iter(), rng);
    let mut steps = Vec::new();
    while steps.len() < horizon && !mdp.terminal[state] {
        let log_probs: Vec<f64> = policy.row(state).iter().map(|p| p.ln()).collect();
        let action = categorical::sample(&log_probs, rng);
        let slipped = layout.map.slip > 0.0 && rng.random::<f64>() < layout.map.slip;
        let taken = if slipped {
            rng.random_range(0..mdp.n_actions())
        } else {
            action
        };
        let next = layout.next_state(state, taken);
        steps.push(Step {
            state,
            action,
            reward: layout.transition_reward(next),
            next,
        });
        state = next;
    }
    steps
}

/// The value estimate V_hat: zero at terminal states, where nothing follows.
pub fn value_estimate(
    mdp: &TabularMdp,
    exact: &DVector<f64>,
    error: ValueError,
    rng: &mut Rng,
) -> DVector<f64> {
    DVector::from_fn(mdp.n_states(), |s, _| {
        let xi: f64 = StandardNormal.sample(rng);
        if mdp.terminal[s] {
            0.0
        } else {
            exact[s] + error.bias + error.noise * xi
        }
    })
}

/// GAE(lambda) at every step of one rollout.
fn gae(steps: &[Step], values: &DVector<f64>, gamma: f64, lambda: f64) -> Vec<f64> {
    let mut estimates = vec![0.0; steps.len()];
    let mut running = 0.0;
    for (t, step) in steps.iter().enumerate().rev() {
        let delta = step.reward + gamma * values[step.next] - values[step.state];
        running = delta + gamma * lambda * running;
        estimates[t] = running;
    }
    estimates
}

/// The k-step estimate at every step of one rollout (fewer steps where the rollout ends).
fn n_step(steps: &[Step], values: &DVector<f64>, gamma: f64, k: usize) -> Vec<f64> {
    (0..steps.len())
        .map(|t| {
            let end = (t + k).min(steps.len());
            let (mut discounted, mut discount) = (0.0, 1.0);
            for step in &steps[t..end] {
                discounted += discount * step.reward;
                discount *= gamma;
            }
            discounted + discount * values[steps[end - 1].next] - values[steps[t].state]
        })
        .collect()
}

/// The running sums of the errors at one (state, action) pair.
#[derive(Debug, Clone, Copy, Default)]
struct PairErrors {
    count: f64,
    sum: f64,
    sum_sq: f64,
}

impl PairErrors {
    fn add(&mut self, error: f64) {
        self.count += 1.0;
        self.sum += error;
        self.sum_sq += error * error;
    }
}

/// Bias^2, variance and MSE over the visited (state, action) pairs, weighted by visits. The
/// standard error of the mean error treats each rollout as one sample of its summed errors, since
/// the errors along one rollout share most of their rewards.
fn error_report(pairs: &[PairErrors], by_rollout: &[(f64, usize)]) -> ErrorReport {
    let (mut n, mut bias_squared, mut variance, mut sum, mut sum_sq) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for pair in pairs.iter().filter(|pair| pair.count > 0.0) {
        // A pair's count times its mean^2, and its count times its variance.
        let mean_part = pair.sum * pair.sum / pair.count;
        bias_squared += mean_part;
        variance += pair.sum_sq - mean_part;
        n += pair.count;
        sum += pair.sum;
        sum_sq += pair.sum_sq;
    }
    let mean_error = sum / n;
    let clustered: f64 = by_rollout
        .iter()
        .map(|&(sum, count)| (sum - count as f64 * mean_error).powi(2))
        .sum();
    ErrorReport {
        bias_squared: bias_squared / n,
        variance: variance / n,
        mse: sum_sq / n,
        mean_error,
        standard_error: clustered.sqrt() / n,
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct Sweep {
    pub lambdas: Vec<(f64, ErrorReport)>,
    pub n_steps: Vec<(usize, ErrorReport)>,
}

/// Every estimator on the same `rollouts` rollouts of length `horizon`.
pub fn sweep(
    layout: &GridLayout,
    policy: &DMatrix<f64>,
    gamma: f64,
    error: ValueError,
    setting: (usize, usize),
    grids: (&[f64], &[usize]),
    rng: &mut Rng,
) -> Result<Sweep, SolveError> {
    let (rollouts, horizon) = setting;
    let mdp = layout.model();
    let exact = evaluate(&mdp, policy, gamma)?;
    let q = mdp.q_from_values(&exact, gamma);
    let values = value_estimate(&mdp, &exact, error, rng);
    let samples: Vec<Vec<Step>> = (0..rollouts)
        .map(|_| rollout(layout, &mdp, policy, horizon, rng))
        .collect();
    let measure = |estimate: &dyn Fn(&[Step]) -> Vec<f64>| {
        let mut pairs = vec![PairErrors::default(); mdp.n_states() * mdp.n_actions()];
        let mut by_rollout = Vec::with_capacity(samples.len());
        for steps in &samples {
            let mut rollout_sum = 0.0;
            for (step, value) in steps.iter().zip(estimate(steps)) {
                let error = value - (q[(step.state, step.action)] - values[step.state]);
                pairs[step.state * mdp.n_actions() + step.action].add(error);
                rollout_sum += error;
            }
            by_rollout.push((rollout_sum, steps.len()));
        }
        error_report(&pairs, &by_rollout)
    };
    let (lambdas, ks) = grids;
    Ok(Sweep {
        lambdas: lambdas
            .iter()
            .map(|&l| (l, measure(&|s| gae(s, &values, gamma, l))))
            .collect(),
        n_steps: ks
            .iter()
            .map(|&k| (k, measure(&|s| n_step(s, &values, gamma, k))))
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::GridMap;
    use crate::seeded_rng;

    const LAMBDAS: [f64; 5] = [0.0, 0.5, 0.9, 0.95, 1.0];
    const KS: [usize; 4] = [1, 2, 4, 16];

    fn room(text: &str) -> (GridLayout, DMatrix<f64>) {
        let layout = GridLayout::new(GridMap::parse(text).unwrap());
        let uniform = layout.model().uniform_policy();
        (layout, uniform)
    }

    const SLIPPERY: &str = "slip = 0.3\nstep_reward = -0.1\nS..\n...\n..G\n";

    /// The uniform policy's estimators on the slippery room.
    fn sweep_room(
        error: (f64, f64),
        gamma: f64,
        setting: (usize, usize),
        lambdas: &[f64],
        ks: &[usize],
        seed: u64,
    ) -> Sweep {
        let (layout, uniform) = room(SLIPPERY);
        let error = ValueError {
            bias: error.0,
            noise: error.1,
        };
        sweep(
            &layout,
            &uniform,
            gamma,
            error,
            setting,
            (lambdas, ks),
            &mut seeded_rng(seed),
        )
        .unwrap()
    }

    #[test]
    fn with_the_exact_values_every_estimator_is_unbiased() {
        let sweep = sweep_room((0.0, 0.0), 0.9, (3000, 30), &LAMBDAS, &KS, 1);
        for (name, report) in sweep
            .lambdas
            .iter()
            .map(|(l, r)| (format!("lambda {l}"), r))
            .chain(sweep.n_steps.iter().map(|(k, r)| (format!("{k}-step"), r)))
        {
            assert!(
                report.mean_error.abs() <= 4.0 * report.standard_error,
                "{name}: {report:?}"
            );
        }
    }

    #[test]
    fn lambda_one_does_not_care_about_the_value_error_and_lambda_zero_does() {
        // A rollout long enough that every episode ends: no bootstrap at a cut.
        let sweep = sweep_room((0.5, 0.5), 0.9, (3000, 400), &[0.0, 1.0], &[], 2);
        let (td, mc) = (sweep.lambdas[0].1, sweep.lambdas[1].1);
        assert!(
            mc.mean_error.abs() <= 4.0 * mc.standard_error,
            "lambda 1: {mc:?}"
        );
        assert!(
            td.bias_squared > 10.0 * mc.bias_squared,
            "lambda 0 {td:?} against lambda 1 {mc:?}"
        );
    }

    #[test]
    fn with_noisy_transitions_the_variance_grows_with_lambda() {
        let sweep = sweep_room((0.0, 0.0), 0.95, (3000, 60), &LAMBDAS, &[], 3);
        let variances: Vec<f64> = sweep.lambdas.iter().map(|(_, r)| r.variance).collect();
        for pair in variances.windows(2) {
            assert!(
                pair[1] >= 0.98 * pair[0],
                "the variance fell as lambda grew: {variances:?}"
            );
        }
        assert!(variances[4] > 2.0 * variances[0], "{variances:?}");
    }
}
