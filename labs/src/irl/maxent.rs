//! Maximum-entropy inverse RL (Ziebart et al. 2008, in its causal form, Ziebart 2010) on a
//! gridworld's exact model, slip included.
//!
//! The reward is linear in state features, R(s) = w^T x(s). Each iteration:
//! 1. backward: finite-horizon soft value iteration under R gives pi_t(a|s);
//! 2. forward: the expected state visits D(s) = sum_{t<H} gamma^t P(s_t = s) from the start
//!    distribution under pi;
//! 3. gradient of the demonstrations' log-likelihood: mu_E - sum_s D(s) x(s), the expert's
//!    feature counts minus the learner's; an Adam step on w climbs it.
//!
//! At gamma = 1 this is the gradient of the mean log-likelihood of the demonstrated actions:
//! exactly on deterministic dynamics, and in expectation over the dynamics when the map slips
//! (a sampled next state is not the expected one). It vanishes where the visits match. A demonstration that ended in a terminal
//! state stays there for the rest of the horizon, as the model's absorbing terminal states do.

use crate::imitation::trajectory::Trajectory;
use crate::tabular::soft_value_iteration::{
    Dynamics, Reachable, SoftValues, soft_value_iteration_on,
};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::sync::Arc;

/// What one iteration reached.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct IterationReport {
    pub iteration: usize,
    /// The mean log-likelihood of a demonstration's actions under the current soft policy
    /// (null when learning from an exact visitation rather than demonstrations).
    pub log_likelihood: Option<f64>,
    /// ||mu_E - mu(pi)||_2: zero at feature match.
    pub gradient_norm: f64,
    /// max_s |D_E(s) - D(s)|.
    pub visitation_gap: f64,
}

/// When to stop: a small gradient, matched visits, or enough iterations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StoppingRule {
    pub gradient_norm: f64,
    pub visitation_gap: f64,
    pub max_iterations: usize,
}

impl StoppingRule {
    /// Visits matched in every state to a thousandth of the horizon (of an episode's steps), or
    /// 300 iterations.
    pub fn for_horizon(horizon: usize) -> Self {
        StoppingRule {
            gradient_norm: 1e-6,
            visitation_gap: 1e-3 * horizon as f64,
            max_iterations: 300,
        }
    }
}

#[derive(Clone)]
pub struct MaxEntIrl {
    dynamics: Arc<dyn Dynamics>,
    features: SparseFeatures,
    start: DVector<f64>,
    horizon: usize,
    gamma: f64,
    expert_visitation: DVector<f64>,
    expert_counts: DVector<f64>,
    demonstrated: DemonstratedSteps,
    /// Where the learner or a demonstration can be at each step: all an iteration reads.
    reachable: Reachable,
    /// The last iteration's backward pass, written over by the next.
    soft: SoftValues,
    pub weights: DVector<f64>,
    learning_rate: f64,
    moments: (DVector<f64>, DVector<f64>),
    pub iteration: usize,
}

/// A row of features per state, kept as its nonzero entries: one-hot, coordinate and cell-type
/// features have one or two a state.
#[derive(Debug, Clone)]
pub struct SparseFeatures {
    dim: usize,
    rows: Vec<Vec<(usize, f64)>>,
}

impl SparseFeatures {
    /// Rows of `dim` features, each given by its nonzero entries (j, x) in order of j.
    pub fn new(dim: usize, rows: Vec<Vec<(usize, f64)>>) -> Self {
        SparseFeatures { dim, rows }
    }

    /// x(s)^T w for every state.
    fn times(&self, w: &DVector<f64>) -> DVector<f64> {
        DVector::from_iterator(
            self.rows.len(),
            self.rows
                .iter()
                .map(|row| row.iter().map(|&(j, x)| x * w[j]).sum()),
        )
    }

    /// sum_s d(s) x(s).
    fn weighted_sum(&self, d: &DVector<f64>) -> DVector<f64> {
        let mut total = DVector::zeros(self.dim);
        for (row, &weight) in self.rows.iter().zip(d.iter()) {
            for &(j, x) in row {
                total[j] += weight * x;
            }
        }
        total
    }
}

/// The demonstrations' steps within the horizon, (t, s, a), each distinct one kept once:
/// demonstrations from one start share their first steps, and the likelihood takes one
/// logarithm a distinct step.
#[derive(Debug, Clone, Default)]
struct DemonstratedSteps {
    distinct: Vec<(usize, usize, usize)>,
    /// Every step of every demonstration in turn, as its place in `distinct`.
    in_order: Vec<usize>,
    demonstrations: usize,
}

impl DemonstratedSteps {
    /// Per demonstration, the states and actions of its steps.
    fn new(demonstrated: &[Vec<(usize, usize)>]) -> Self {
        let mut steps = DemonstratedSteps {
            demonstrations: demonstrated.len(),
            ..Self::default()
        };
        let mut place = std::collections::HashMap::new();
        for (t, &(s, a)) in demonstrated.iter().flat_map(|d| d.iter().enumerate()) {
            let next = steps.distinct.len();
            let i = *place.entry((t, s, a)).or_insert(next);
            if i == next {
                steps.distinct.push((t, s, a));
            }
            steps.in_order.push(i);
        }
        steps
    }

    /// The mean over demonstrations of the sum of log pi_t(a|s) over their steps, added in
    /// the demonstrations' order.
    fn mean_log_likelihood(&self, soft: &SoftValues) -> Option<f64> {
        if self.demonstrations == 0 {
            return None;
        }
        let logs: Vec<f64> = self
            .distinct
            .iter()
            .map(|&(t, s, a)| soft.policy[t][(s, a)].ln())
            .collect();
        let total: f64 = self.in_order.iter().map(|&i| logs[i]).sum();
        Some(total / self.demonstrations as f64)
    }
}

/// Expected visits per demonstration within the horizon, each step weighted gamma^t; a
/// terminal demonstration's last state repeats to the horizon.
pub fn demonstrated_visits(
    demonstrations: &[Trajectory],
    n_states: usize,
    horizon: usize,
    gamma: f64,
) -> DVector<f64> {
    let mut visits = DVector::zeros(n_states);
    for demonstration in demonstrations {
        let states: Vec<usize> = demonstration.obs.iter().map(|o| o[0] as usize).collect();
        let (mut weight, last) = (1.0, *states.last().expect("one observation at least"));
        for t in 0..horizon {
            let state = match states.get(t) {
                Some(&s) if t < demonstration.acts.len() => s,
                _ if demonstration.terminal => last,
                _ => break,
            };
            visits[state] += weight;
            weight *= gamma;
        }
    }
    visits / demonstrations.len().max(1) as f64
}

impl MaxEntIrl {
    /// Learning from demonstrations (gridworld trajectories: each observation a state index).
    pub fn from_demonstrations(
        dynamics: Arc<dyn Dynamics>,
        features: SparseFeatures,
        start: DVector<f64>,
        demonstrations: &[Trajectory],
        horizon: usize,
        gamma: f64,
    ) -> Result<Self, String> {
        if demonstrations.is_empty() {
            return Err("MaxEnt IRL needs at least one demonstration".into());
        }
        let n = dynamics.n_states();
        let visits = demonstrated_visits(demonstrations, n, horizon, gamma);
        let demonstrated: Vec<Vec<(usize, usize)>> = demonstrations
            .iter()
            .map(|d| {
                let states = d.obs.iter().map(|o| o[0] as usize);
                states.zip(d.acts.iter().copied()).take(horizon).collect()
            })
            .collect();
        let mut irl = Self::from_visitation(dynamics, features, start, visits, horizon, gamma)?;
        irl.demonstrated = DemonstratedSteps::new(&demonstrated);
        let visited = irl.demonstrated.distinct.iter().map(|&(t, s, _)| (t, s));
        irl.reachable = Reachable::new(&*irl.dynamics, &irl.start, visited, horizon);
        Ok(irl)
    }

    /// Learning from an expert's exact expected visits D_E.
    pub fn from_visitation(
        dynamics: Arc<dyn Dynamics>,
        features: SparseFeatures,
        start: DVector<f64>,
        expert_visitation: DVector<f64>,
        horizon: usize,
        gamma: f64,
    ) -> Result<Self, String> {
        if horizon == 0 {
            return Err("the horizon must be at least 1".into());
        }
        if features.rows.len() != dynamics.n_states() {
            return Err(format!(
                "{} feature rows for {} states",
                features.rows.len(),
                dynamics.n_states()
            ));
        }
        let k = features.dim;
        let reachable = Reachable::new(&*dynamics, &start, [], horizon);
        let soft = SoftValues::zeros(dynamics.n_states(), dynamics.n_actions(), horizon);
        Ok(MaxEntIrl {
            reachable,
            soft,
            expert_counts: features.weighted_sum(&expert_visitation),
            dynamics,
            features,
            start,
            horizon,
            gamma,
            expert_visitation,
            demonstrated: DemonstratedSteps::default(),
            weights: DVector::zeros(k),
            learning_rate: 0.3,
            moments: (DVector::zeros(k), DVector::zeros(k)),
            iteration: 0,
        })
    }

    pub fn with_learning_rate(mut self, learning_rate: f64) -> Self {
        self.learning_rate = learning_rate;
        self
    }

    /// R(s) = w^T x(s).
    pub fn reward(&self) -> DVector<f64> {
        self.features.times(&self.weights)
    }

    pub fn horizon(&self) -> usize {
        self.horizon
    }

    pub fn expert_visitation(&self) -> &DVector<f64> {
        &self.expert_visitation
    }

    /// Solves for the soft-optimal policy under the current reward at every state, and returns
    /// its expected visits. The policy is written into the iteration's arrays (`soft`), which
    /// the next iteration writes over.
    pub fn solve(&mut self) -> DVector<f64> {
        let reward = self.reward();
        soft_value_iteration_on(&*self.dynamics, &reward, self.gamma, None, &mut self.soft);
        self.visits_under(&self.soft.policy)
    }

    /// Solves for the soft-optimal policy under `reward` at discount `gamma` where it is read
    /// (see `reachable`), into the iteration's arrays as `solve` does.
    pub fn solve_where_read(&mut self, reward: &DVector<f64>, gamma: f64) {
        let reachable = Some(&self.reachable);
        soft_value_iteration_on(&*self.dynamics, reward, gamma, reachable, &mut self.soft);
    }

    /// The last solve's, or iteration's, soft values and policy.
    pub fn soft(&self) -> &SoftValues {
        &self.soft
    }

    /// sum_{t<H} gamma^t D_t under `policy` (one matrix per step): the visits of the states
    /// where it acts, weighted as the expert's are.
    pub fn visits_under(&self, policy: &[DMatrix<f64>]) -> DVector<f64> {
        self.visits_following(&policy[..self.horizon])
    }

    /// The visits of a policy that is the same at every step.
    pub fn visits_under_stationary(&self, policy: &DMatrix<f64>) -> DVector<f64> {
        self.visits_following(std::iter::repeat_n(policy, self.horizon))
    }

    fn visits_following<'a>(
        &self,
        policy: impl IntoIterator<Item = &'a DMatrix<f64>>,
    ) -> DVector<f64> {
        let n = self.start.len();
        let (mut current, mut next) = (self.start.clone(), DVector::zeros(n));
        let mut visits = DVector::zeros(n);
        let mut weight = 1.0;
        for (t, pi_t) in policy.into_iter().enumerate() {
            visits.axpy(weight, &current, 1.0);
            weight *= self.gamma;
            if t + 1 < self.horizon {
                next.as_mut_slice().fill(0.0);
                let (d, d_next) = (current.as_slice(), next.as_mut_slice());
                self.dynamics.advance(d, pi_t.as_slice(), d_next);
                std::mem::swap(&mut current, &mut next);
            }
        }
        visits
    }

    /// The mean log-likelihood of a demonstration's actions under `soft`'s policy.
    pub fn log_likelihood(&self, soft: &SoftValues) -> Option<f64> {
        self.demonstrated.mean_log_likelihood(soft)
    }

    /// The demonstrations' mean log-likelihood under the soft-optimal policy of another state
    /// reward: how well that reward explains them.
    pub fn log_likelihood_under(&mut self, reward: &DVector<f64>) -> Option<f64> {
        self.solve_where_read(reward, self.gamma);
        self.log_likelihood(&self.soft)
    }

    pub fn dynamics(&self) -> &dyn Dynamics {
        &*self.dynamics
    }

    /// mu_E - mu(pi) at the current reward, with the visits it came from; the policy is left in
    /// `self.soft`. It is computed only where the learner or a demonstration can be: that is
    /// all the visits and the likelihood read.
    pub fn gradient(&mut self) -> (DVector<f64>, DVector<f64>) {
        self.solve_where_read(&self.reward(), self.gamma);
        let visits = self.visits_under(&self.soft.policy);
        let gradient = &self.expert_counts - self.features.weighted_sum(&visits);
        (gradient, visits)
    }

    /// One iteration: both passes, the gradient, and an Adam step (Kingma and Ba 2015) up the
    /// log-likelihood. The report describes the reward before the step.
    pub fn step(&mut self) -> IterationReport {
        const BETAS: (f64, f64) = (0.9, 0.999);
        let (gradient, visits) = self.gradient();
        self.iteration += 1;
        let report = IterationReport {
            iteration: self.iteration,
            log_likelihood: self.log_likelihood(&self.soft),
            gradient_norm: gradient.norm(),
            visitation_gap: (&self.expert_visitation - &visits).amax(),
        };
        let (m, v) = &mut self.moments;
        *m = &*m * BETAS.0 + &gradient * (1.0 - BETAS.0);
        *v = &*v * BETAS.1 + gradient.map(|g| g * g) * (1.0 - BETAS.1);
        let t = self.iteration as i32;
        let (m_hat, v_hat) = (&*m / (1.0 - BETAS.0.powi(t)), &*v / (1.0 - BETAS.1.powi(t)));
        let lr = self.learning_rate;
        self.weights += m_hat.zip_map(&v_hat, |m, v| lr * m / (v.sqrt() + 1e-8));
        report
    }

    /// Iterates until `rule` says stop; every iteration's report.
    pub fn run(&mut self, rule: StoppingRule) -> Vec<IterationReport> {
        let mut reports = Vec::new();
        loop {
            let report = self.step();
            reports.push(report);
            let done = report.gradient_norm <= rule.gradient_norm
                || report.visitation_gap <= rule.visitation_gap
                || reports.len() >= rule.max_iterations;
            if done {
                return reports;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::{Features, GridLayout, GridMap};
    use crate::imitation::trajectory::Trajectory;
    use crate::irl::lab::FeatureSet;
    use crate::tabular::soft_value_iteration::{occupancy, soft_value_iteration};
    use rand::Rng as _;

    const HORIZON: usize = 20;

    /// A 5 x 5 room (slipping with probability `slip`) whose true reward (one-hot features, so
    /// in their span) pays most in the far corner.
    fn room_with(slip: f64) -> (GridLayout, Arc<dyn Dynamics>, SparseFeatures, DVector<f64>) {
        let text = format!("slip = {slip}\nS....\n.....\n..#..\n.....\n.....\n");
        let layout = GridLayout::new(GridMap::parse(&text).unwrap());
        let transitions: Arc<dyn Dynamics> = Arc::new(layout.slip_dynamics());
        let features = FeatureSet::one(Features::OneHot).sparse(&layout);
        let n = layout.n_states();
        let truth = DVector::from_fn(n, |s, _| {
            let (r, c) = layout.positions[s];
            (r + c) as f64 / 8.0 - 0.3
        });
        (layout, transitions, features, truth)
    }

    fn room() -> (GridLayout, Arc<dyn Dynamics>, SparseFeatures, DVector<f64>) {
        room_with(0.1)
    }

    fn expert(transitions: &Arc<dyn Dynamics>, truth: &DVector<f64>) -> SoftValues {
        soft_value_iteration(&**transitions, truth, HORIZON, 1.0)
    }

    /// Episodes of the soft-optimal expert, sampled on the model.
    fn sampled(
        layout: &GridLayout,
        soft: &SoftValues,
        episodes: usize,
        seed: u64,
    ) -> Vec<Trajectory> {
        let model = layout.model();
        let successors = crate::tabular::mdp::Successors::of(&model);
        let mut rng = crate::seeded_rng(seed);
        let start = (0..layout.n_states())
            .find(|&s| model.start[s] > 0.0)
            .unwrap();
        (0..episodes)
            .map(|_| {
                let mut state = start;
                let mut trajectory = Trajectory {
                    obs: vec![vec![state as f32]],
                    acts: Vec::new(),
                    rews: Vec::new(),
                    terminal: false,
                };
                for t in 0..HORIZON {
                    let u: f64 = rng.random();
                    let mut cumulative = 0.0;
                    let action = (0..4)
                        .find(|&a| {
                            cumulative += soft.policy[t][(state, a)];
                            u < cumulative
                        })
                        .unwrap_or(3);
                    state = successors.sample(state, action, &mut rng);
                    trajectory.acts.push(action);
                    trajectory.rews.push(0.0);
                    trajectory.obs.push(vec![state as f32]);
                }
                trajectory
            })
            .collect()
    }

    fn rule(max_iterations: usize) -> StoppingRule {
        StoppingRule {
            gradient_norm: 1e-6,
            visitation_gap: 1e-4,
            max_iterations,
        }
    }

    /// The expected true return over the horizon of the finite-horizon optimal (hard) policy
    /// under `reward`.
    fn true_return_of_optimal(
        transitions: &Arc<dyn Dynamics>,
        start: &DVector<f64>,
        reward: &DVector<f64>,
        truth: &DVector<f64>,
    ) -> f64 {
        // A soft policy at a large inverse temperature is the hard optimal policy to rounding.
        let sharp = soft_value_iteration(&**transitions, &(reward * 1e3), HORIZON, 1.0);
        let (per_step, _) = occupancy(&**transitions, &sharp.policy, start, 1.0);
        per_step[..HORIZON].iter().map(|d| d.dot(truth)).sum()
    }

    #[test]
    fn from_the_exact_expert_visits_it_matches_them_and_its_reward_earns_the_experts_return() {
        let (layout, transitions, features, truth) = room();
        let model = layout.model();
        let soft = expert(&transitions, &truth);
        let (per_step, _) = occupancy(&*transitions, &soft.policy, &model.start, 1.0);
        let expert_visits: DVector<f64> = per_step[..HORIZON].iter().sum();
        let expert_return = expert_visits.dot(&truth);
        let mut irl = MaxEntIrl::from_visitation(
            transitions.clone(),
            features,
            model.start.clone(),
            expert_visits,
            HORIZON,
            1.0,
        )
        .unwrap();
        let reports = irl.run(rule(3000));
        let last = reports.last().unwrap();
        assert!(
            last.visitation_gap < 1e-3,
            "{last:?} after {} iterations",
            reports.len()
        );
        let learned = true_return_of_optimal(&transitions, &model.start, &irl.reward(), &truth);
        assert!(
            learned >= 0.95 * expert_return,
            "{learned} against {expert_return}"
        );
    }

    /// On deterministic dynamics, where the likelihood's gradient is exactly the feature gap.
    #[test]
    fn the_gradient_is_the_log_likelihoods_and_vanishes_at_feature_match() {
        let (layout, transitions, features, truth) = room_with(0.0);
        let model = layout.model();
        let demonstrations = sampled(&layout, &expert(&transitions, &truth), 30, 1);
        let mut irl = MaxEntIrl::from_demonstrations(
            transitions,
            features,
            model.start.clone(),
            &demonstrations,
            HORIZON,
            1.0,
        )
        .unwrap();
        irl.weights = DVector::from_fn(irl.weights.len(), |i, _| ((i * 7) % 5) as f64 * 0.1);
        let (gradient, ..) = irl.gradient();
        let h = 1e-6;
        for i in [0, 6, 13, 23] {
            let at = |delta: f64| {
                let mut shifted = irl.clone();
                shifted.weights[i] += delta;
                shifted.solve();
                shifted.log_likelihood(shifted.soft()).unwrap()
            };
            let numeric = (at(h) - at(-h)) / (2.0 * h);
            assert!(
                (numeric - gradient[i]).abs() < 1e-5,
                "w[{i}]: {numeric} vs {}",
                gradient[i]
            );
        }
        let reports = irl.run(rule(5000));
        let first = reports.first().unwrap().gradient_norm;
        let last = reports.last().unwrap().gradient_norm;
        assert!(last < 1e-3 * first, "{first} -> {last}");
    }

    #[test]
    fn fewer_demonstrations_match_the_experts_exact_visits_less_well() {
        let (layout, transitions, features, truth) = room();
        let model = layout.model();
        let soft = expert(&transitions, &truth);
        let (per_step, _) = occupancy(&*transitions, &soft.policy, &model.start, 1.0);
        let exact: DVector<f64> = per_step[..HORIZON].iter().sum();
        let gap_with = |episodes: usize| {
            let demonstrations = sampled(&layout, &soft, episodes, 2);
            let mut irl = MaxEntIrl::from_demonstrations(
                transitions.clone(),
                features.clone(),
                model.start.clone(),
                &demonstrations,
                HORIZON,
                1.0,
            )
            .unwrap();
            irl.run(rule(2000));
            (&irl.solve() - &exact).amax()
        };
        let (few, many) = (gap_with(5), gap_with(500));
        assert!(many < 0.5 * few, "5 episodes: {few}, 500: {many}");
    }
}
