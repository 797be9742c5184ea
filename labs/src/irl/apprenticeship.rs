//! Feature matching and apprenticeship learning by the projection method (Abbeel and Ng 2004).
//!
//! A policy's feature expectations mu(pi) = sum_{t<H} E_pi[x(s_t)] are computed exactly from the
//! model. If the reward is w^T x with ||w||_inf <= 1, then |w^T mu(pi) - w^T mu_E| <=
//! ||mu(pi) - mu_E||_1 (Hoelder): a policy whose feature expectations are within epsilon of the
//! expert's earns within epsilon of the expert's return under every such reward.
//!
//! The projection method: start from the uniform policy; in each iteration
//! 1. w = mu_E - mu_bar, and t = ||w||_2 (stop when t <= epsilon);
//! 2. pi_i = the optimal policy for the reward w^T x;
//! 3. mu_bar moves to the projection of mu_E onto the line from mu_bar to mu(pi_i).
//!
//! mu_bar is then the feature expectation of a mixture of the policies found (pick pi_j with
//! probability lambda_j for a whole episode), whose weights are tracked alongside.

use crate::tabular::soft_value_iteration::{Dynamics, occupancy, soft_value_iteration};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::sync::Arc;

/// The expected visits to each state of a (time-varying) policy from `start` over the
/// horizon, one step per entry of `policy`.
pub fn expected_visits(
    dynamics: &dyn Dynamics,
    start: &DVector<f64>,
    policy: &[DMatrix<f64>],
) -> DVector<f64> {
    let (per_step, _) = occupancy(dynamics, policy, start, 1.0);
    per_step[..policy.len()].iter().sum()
}

/// The exact feature expectations of a policy: sum_s D(s) x(s).
pub fn feature_expectations(
    dynamics: &dyn Dynamics,
    features: &DMatrix<f64>,
    start: &DVector<f64>,
    policy: &[DMatrix<f64>],
) -> DVector<f64> {
    features.tr_mul(&expected_visits(dynamics, start, policy))
}

/// The finite-horizon optimal policy for the state reward `reward`: the soft-optimal one at an
/// inverse temperature so large that it picks the best action to rounding.
pub fn optimal_policy(
    dynamics: &dyn Dynamics,
    reward: &DVector<f64>,
    horizon: usize,
) -> Vec<DMatrix<f64>> {
    soft_value_iteration(dynamics, &sharpened(reward), horizon, 1.0).policy
}

/// `reward` at that inverse temperature: scaled so that its largest magnitude is 1000.
pub fn sharpened(reward: &DVector<f64>) -> DVector<f64> {
    reward * (1e3 / reward.amax().max(1e-12))
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProjectionStep {
    pub iteration: usize,
    /// t = ||mu_E - mu_bar||_2 before this iteration's policy is added.
    pub margin: f64,
    pub weights: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Apprenticeship {
    pub steps: Vec<ProjectionStep>,
    /// The mixture: lambda_j for each policy found, the uniform start first.
    pub mixture: Vec<f64>,
    /// mu_bar, the mixture's feature expectations.
    pub mixture_features: Vec<f64>,
    /// ||mu_bar - mu_E||_1: the bound on the return gap under any ||w||_inf <= 1.
    pub l1_gap: f64,
    #[serde(skip)]
    pub policies: Vec<Vec<DMatrix<f64>>>,
}

/// The projection method one iteration at a time.
pub struct Projection {
    dynamics: Arc<dyn Dynamics>,
    features: DMatrix<f64>,
    start: DVector<f64>,
    expert: DVector<f64>,
    horizon: usize,
    /// Stop at t <= epsilon, or after this many iterations.
    epsilon: f64,
    max_iterations: usize,
    mu_bar: DVector<f64>,
    mixture: Vec<f64>,
    policies: Vec<Vec<DMatrix<f64>>>,
    steps: Vec<ProjectionStep>,
    /// t reached epsilon, or the last policy brought mu_bar no nearer.
    done: bool,
}

impl Projection {
    /// From the uniform policy, whose feature expectations are the first mu_bar.
    pub fn new(
        dynamics: Arc<dyn Dynamics>,
        features: DMatrix<f64>,
        start: DVector<f64>,
        expert: DVector<f64>,
        horizon: usize,
        (epsilon, max_iterations): (f64, usize),
    ) -> Self {
        let (n, n_actions) = (dynamics.n_states(), dynamics.n_actions());
        let uniform = vec![DMatrix::from_element(n, n_actions, 1.0 / n_actions as f64); horizon];
        let mu_bar = feature_expectations(&*dynamics, &features, &start, &uniform);
        Projection {
            dynamics,
            features,
            start,
            expert,
            horizon,
            epsilon,
            max_iterations,
            mu_bar,
            mixture: vec![1.0],
            policies: vec![uniform],
            steps: Vec::new(),
            done: false,
        }
    }

    pub fn finished(&self) -> bool {
        self.done || self.steps.len() >= self.max_iterations
    }

    /// One iteration: w and t; unless t <= epsilon, the optimal policy for w^T x, and mu_bar
    /// projected towards its feature expectations.
    pub fn step(&mut self) -> &ProjectionStep {
        let w = &self.expert - &self.mu_bar;
        self.steps.push(ProjectionStep {
            iteration: self.steps.len() + 1,
            margin: w.norm(),
            weights: w.iter().copied().collect(),
        });
        if w.norm() <= self.epsilon {
            self.done = true;
            return self.steps.last().expect("just pushed");
        }
        let policy = optimal_policy(&*self.dynamics, &(&self.features * &w), self.horizon);
        let mu = feature_expectations(&*self.dynamics, &self.features, &self.start, &policy);
        let towards = &mu - &self.mu_bar;
        let length = towards.norm_squared();
        if length <= f64::EPSILON {
            self.done = true;
        } else {
            // The projection of mu_E onto the segment from mu_bar to mu (clamped to it, so the
            // mixture's weights stay a distribution).
            let alpha = (towards.dot(&w) / length).clamp(0.0, 1.0);
            self.mu_bar += &towards * alpha;
            for lambda in &mut self.mixture {
                *lambda *= 1.0 - alpha;
            }
            self.mixture.push(alpha);
            self.policies.push(policy);
        }
        self.steps.last().expect("just pushed")
    }

    /// The policies found, the uniform start first, and each one's chance in the mixture.
    pub fn policies(&self) -> (&[Vec<DMatrix<f64>>], &[f64]) {
        (&self.policies, &self.mixture)
    }

    /// The last iteration's reward w^T x(s) for every state.
    pub fn last_reward(&self) -> Option<DVector<f64>> {
        let w = DVector::from_column_slice(&self.steps.last()?.weights);
        Some(&self.features * w)
    }

    /// ||mu_bar - mu_E||_1 now.
    pub fn l1_gap(&self) -> f64 {
        (&self.mu_bar - &self.expert).lp_norm(1)
    }

    pub fn result(&self) -> Apprenticeship {
        Apprenticeship {
            steps: self.steps.clone(),
            l1_gap: self.l1_gap(),
            mixture: self.mixture.clone(),
            mixture_features: self.mu_bar.iter().copied().collect(),
            policies: self.policies.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::{Features, GridLayout, GridMap};

    const HORIZON: usize = 15;

    fn room() -> (
        GridLayout,
        crate::tabular::soft_value_iteration::SlipDynamics,
    ) {
        let layout = GridLayout::new(GridMap::parse("slip = 0.1\nS...\n.#..\n...G\n").unwrap());
        let dynamics = layout.slip_dynamics();
        (layout, dynamics)
    }

    #[test]
    fn the_projection_reaches_the_experts_features_and_the_bound_holds_for_every_small_w() {
        let (layout, dynamics) = room();
        let features = layout.feature_matrix(Features::OneHot);
        let start = layout.model().start;
        let truth = layout.state_reward();
        let expert_policy = optimal_policy(&dynamics, &truth, HORIZON);
        let expert = feature_expectations(&dynamics, &features, &start, &expert_policy);
        let mut method = Projection::new(
            Arc::new(dynamics.clone()),
            features.clone(),
            start.clone(),
            expert.clone(),
            HORIZON,
            (1e-3, 200),
        );
        while !method.finished() {
            method.step();
        }
        let found = method.result();
        let margins: Vec<f64> = found.steps.iter().map(|s| s.margin).collect();
        assert!(
            margins.last().unwrap() < &(0.05 * margins[0]),
            "{margins:?}"
        );
        assert!((found.mixture.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        // The mixture's true return is the lambda-weighted returns of its policies.
        let returns: Vec<f64> = found
            .policies
            .iter()
            .map(|p| feature_expectations(&dynamics, &features, &start, p).dot(&truth))
            .collect();
        let mixture_return: f64 = found.mixture.iter().zip(&returns).map(|(l, r)| l * r).sum();
        let mu_bar = DVector::from_vec(found.mixture_features.clone());
        assert!((mixture_return - mu_bar.dot(&truth)).abs() < 1e-9);
        // The true reward is within [-1, 1], so the mixture earns within the L1 gap of the expert.
        assert!(truth.amax() <= 1.0);
        assert!((mixture_return - expert.dot(&truth)).abs() <= found.l1_gap + 1e-12);
        // The gap reported is ||mu_bar - mu_E||_1, which w = sign(mu_bar - mu_E) reaches.
        assert!(((&mu_bar - &expert).lp_norm(1) - found.l1_gap).abs() < 1e-9);
        let sign = (&mu_bar - &expert).map(f64::signum);
        assert!(((sign.dot(&mu_bar) - sign.dot(&expert)) - found.l1_gap).abs() < 1e-9);
    }
}
