//! The two passes of maximum-causal-entropy IRL (Ziebart 2010) on a finite horizon H, with a
//! state-only reward r(s):
//! backward, soft value iteration: Q_{H-1}(s, a) = r(s); Q_t(s, a) = r(s) + gamma sum_s' P(s'|s,a)
//! V_{t+1}(s'); V_t(s) = log sum_a exp Q_t(s, a); pi_t(a|s) = exp(Q_t(s, a) - V_t(s));
//! forward, occupancy: D_0 = mu_0, D_{t+1}(s') = sum_{s,a} D_t(s) pi_t(a|s) P(s'|s, a) for
//! t < H, and the discounted occupancy sum_{t=0}^{H} gamma^t D_t.
//! These are the conventions of the `imitation` library's `mce_partition_fh` and
//! `mce_occupancy_measures`.

use nalgebra::{DMatrix, DVector};

/// The dynamics both passes need, a state at a time.
pub trait Dynamics: Send + Sync {
    fn n_states(&self) -> usize;
    fn n_actions(&self) -> usize;
    /// `expected[a]` = sum_s' P(s' | s, a) v(s'), for every action.
    fn expected_next(&self, s: usize, v: &DVector<f64>, expected: &mut [f64]);
    /// `out[s']` += sum_a flow[a] P(s' | s, a).
    fn spread(&self, s: usize, flow: &[f64], out: &mut DVector<f64>);
}

/// P(s' | s, a) kept, for each (state, action), as its few successors: a gridworld step reaches
/// at most five states, so both passes cost |S| |A| times a handful, not |S|^2 |A|.
#[derive(Debug, Clone, PartialEq)]
pub struct SparseTransitions {
    n_states: usize,
    n_actions: usize,
    /// At s * n_actions + a: (s', P(s' | s, a)) for every s' with P > 0.
    successors: Vec<Vec<(usize, f64)>>,
}

impl SparseTransitions {
    /// From one |S| x |S| matrix per action, `transition[a][(s, s')]`.
    pub fn from_dense(transition: &[DMatrix<f64>]) -> Self {
        let (n_states, n_actions) = (transition[0].nrows(), transition.len());
        let mut successors = vec![Vec::new(); n_states * n_actions];
        for (a, p_a) in transition.iter().enumerate() {
            // Column-major: column s' holds P(s' | s, a) for every s.
            for (next, column) in p_a.as_slice().chunks_exact(n_states).enumerate() {
                for (s, &p) in column.iter().enumerate().filter(|&(_, &p)| p > 0.0) {
                    successors[s * n_actions + a].push((next, p));
                }
            }
        }
        SparseTransitions {
            n_states,
            n_actions,
            successors,
        }
    }
}

impl Dynamics for SparseTransitions {
    fn n_states(&self) -> usize {
        self.n_states
    }

    fn n_actions(&self) -> usize {
        self.n_actions
    }

    fn expected_next(&self, s: usize, v: &DVector<f64>, expected: &mut [f64]) {
        for (a, e) in expected.iter_mut().enumerate() {
            *e = self.successors[s * self.n_actions + a]
                .iter()
                .map(|&(s2, p)| p * v[s2])
                .sum();
        }
    }

    fn spread(&self, s: usize, flow: &[f64], out: &mut DVector<f64>) {
        for (a, &f) in flow.iter().enumerate() {
            for &(s2, p) in &self.successors[s * self.n_actions + a] {
                out[s2] += f * p;
            }
        }
    }
}

/// Slipping dynamics, as a gridworld's: the intended action a is executed as `taken` with
/// probability `mixing[(a, taken)]`, the same in every state, and an executed action leads to
/// one state. Each pass then gathers |A| values a state and mixes them, instead of visiting
/// every successor of every action.
#[derive(Debug, Clone, PartialEq)]
pub struct SlipDynamics {
    n_actions: usize,
    /// At s * n_actions + taken: the state the executed action leads to.
    next: Vec<usize>,
    /// At a * n_actions + taken: P(taken | a).
    mixing: Vec<f64>,
}

/// The most actions slipping dynamics hold (a gridworld has 4), so a state's reached values
/// fit on the stack.
const MAX_SLIP_ACTIONS: usize = 8;

impl SlipDynamics {
    pub fn new(next: Vec<usize>, mixing: &DMatrix<f64>) -> Self {
        let n_actions = mixing.nrows();
        assert!(n_actions <= MAX_SLIP_ACTIONS, "{n_actions} actions");
        SlipDynamics {
            n_actions,
            next,
            mixing: (0..n_actions * n_actions)
                .map(|i| mixing[(i / n_actions, i % n_actions)])
                .collect(),
        }
    }
}

impl Dynamics for SlipDynamics {
    fn n_states(&self) -> usize {
        self.next.len() / self.n_actions
    }

    fn n_actions(&self) -> usize {
        self.n_actions
    }

    fn expected_next(&self, s: usize, v: &DVector<f64>, expected: &mut [f64]) {
        let n = self.n_actions;
        let mut reached = [0.0; MAX_SLIP_ACTIONS];
        for (r, &s2) in reached.iter_mut().zip(&self.next[s * n..(s + 1) * n]) {
            *r = v[s2];
        }
        for (e, mixing) in expected.iter_mut().zip(self.mixing.chunks_exact(n)) {
            *e = mixing.iter().zip(&reached).map(|(m, r)| m * r).sum();
        }
    }

    fn spread(&self, s: usize, flow: &[f64], out: &mut DVector<f64>) {
        let n = self.n_actions;
        for (taken, &s2) in self.next[s * n..(s + 1) * n].iter().enumerate() {
            let executed: f64 = flow
                .iter()
                .zip(self.mixing[taken..].iter().step_by(n))
                .map(|(f, m)| f * m)
                .sum();
            out[s2] += executed;
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct SoftValues {
    /// `values[t][s]` = V_t(s), t in 0..H.
    pub values: Vec<DVector<f64>>,
    /// `policy[t][(s, a)]` = pi_t(a|s), t in 0..H.
    pub policy: Vec<DMatrix<f64>>,
}

/// The backward pass: soft (log-sum-exp) Bellman backups from the horizon down to t = 0.
pub fn soft_value_iteration(
    dynamics: &dyn Dynamics,
    state_reward: &DVector<f64>,
    horizon: usize,
    gamma: f64,
) -> SoftValues {
    let (n_states, n_actions) = (dynamics.n_states(), dynamics.n_actions());
    let mut values = vec![DVector::zeros(n_states); horizon];
    let mut policy = vec![DMatrix::zeros(n_states, n_actions); horizon];
    let mut q = vec![0.0; n_actions];
    for t in (0..horizon).rev() {
        let (now, later) = values.split_at_mut(t + 1);
        for s in 0..n_states {
            match later.first() {
                Some(next) => dynamics.expected_next(s, next, &mut q),
                None => q.fill(0.0),
            }
            for q_a in q.iter_mut() {
                *q_a = state_reward[s] + gamma * *q_a;
            }
            // log sum_a exp Q, shifted by the largest Q so nothing overflows; pi_t(a|s) =
            // exp(Q - V) is each shifted exponential over their sum.
            let max = q.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            for q_a in q.iter_mut() {
                *q_a = (*q_a - max).exp();
            }
            let total: f64 = q.iter().sum();
            now[t][s] = max + total.ln();
            for (a, &e) in q.iter().enumerate() {
                policy[t][(s, a)] = e / total;
            }
        }
    }
    SoftValues { values, policy }
}

/// The forward pass: the state distribution at each of the H + 1 time steps, and their
/// gamma-discounted sum.
pub fn occupancy(
    dynamics: &dyn Dynamics,
    policy: &[DMatrix<f64>],
    start: &DVector<f64>,
    gamma: f64,
) -> (Vec<DVector<f64>>, DVector<f64>) {
    let mut per_step = vec![start.clone()];
    let mut flow = vec![0.0; dynamics.n_actions()];
    for pi_t in policy {
        let current = per_step.last().unwrap();
        let mut next = DVector::zeros(current.len());
        for s in (0..dynamics.n_states()).filter(|&s| current[s] > 0.0) {
            for (a, f) in flow.iter_mut().enumerate() {
                *f = current[s] * pi_t[(s, a)];
            }
            dynamics.spread(s, &flow, &mut next);
        }
        per_step.push(next);
    }
    let mut discounted = DVector::zeros(start.len());
    let mut weight = 1.0;
    for d in &per_step {
        discounted.axpy(weight, d, 1.0);
        weight *= gamma;
    }
    (per_step, discounted)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Deserialize)]
    struct Reference {
        cases: Vec<Case>,
    }

    #[derive(Deserialize)]
    struct Case {
        horizon: usize,
        discount: f64,
        transition: Vec<Vec<Vec<f64>>>,
        initial_state_dist: Vec<f64>,
        state_reward: Vec<f64>,
        soft_v: Vec<Vec<f64>>,
        policy: Vec<Vec<Vec<f64>>>,
        state_dist_per_t: Vec<Vec<f64>>,
        occupancy_discounted: Vec<f64>,
    }

    fn assert_close(
        got: impl Iterator<Item = f64>,
        expected: impl Iterator<Item = f64>,
        what: &str,
    ) {
        let mut count = 0;
        for (g, e) in got.zip(expected) {
            assert!((g - e).abs() < 1e-9, "{what}: {g} vs {e}");
            count += 1;
        }
        assert!(count > 0);
    }

    /// A gridworld's slips give the passes of its full model.
    #[test]
    fn slip_dynamics_are_the_models_transitions() {
        use crate::env::gridworld::{GridLayout, GridMap};
        let layout = GridLayout::new(GridMap::parse("slip = 0.3\nS..#\n.#.G\n...X\n").unwrap());
        let model = layout.model();
        let (sparse, slips) = (
            SparseTransitions::from_dense(&model.transition),
            layout.slip_dynamics(),
        );
        let reward = DVector::from_fn(layout.n_states(), |s, _| (s as f64 * 0.37).sin());
        let (a, b) = (
            soft_value_iteration(&sparse, &reward, 12, 0.95),
            soft_value_iteration(&slips, &reward, 12, 0.95),
        );
        for t in 0..12 {
            assert!((&a.values[t] - &b.values[t]).amax() < 1e-12);
            assert!((&a.policy[t] - &b.policy[t]).amax() < 1e-12);
        }
        let (d_a, _) = occupancy(&sparse, &a.policy, &model.start, 0.95);
        let (d_b, _) = occupancy(&slips, &b.policy, &model.start, 0.95);
        for (x, y) in d_a.iter().zip(&d_b) {
            assert!((x - y).amax() < 1e-12);
        }
    }

    #[test]
    fn reproduces_imitation_mce_passes_to_1e9() {
        let reference: Reference =
            serde_json::from_str(include_str!("../../testdata/mce_soft_value_iteration.json"))
                .unwrap();
        assert!(!reference.cases.is_empty());
        for (i, case) in reference.cases.iter().enumerate() {
            let n = case.state_reward.len();
            let n_actions = case.transition[0].len();
            let transition: Vec<DMatrix<f64>> = (0..n_actions)
                .map(|a| DMatrix::from_fn(n, n, |s, s2| case.transition[s][a][s2]))
                .collect();
            let reward = DVector::from_vec(case.state_reward.clone());
            let transition = SparseTransitions::from_dense(&transition);
            let soft = soft_value_iteration(&transition, &reward, case.horizon, case.discount);
            assert_eq!(soft.values.len(), case.soft_v.len());
            for t in 0..case.horizon {
                assert_close(
                    soft.values[t].iter().copied(),
                    case.soft_v[t].iter().copied(),
                    &format!("case {i} V[{t}]"),
                );
                let expected = (0..n).flat_map(|s| case.policy[t][s].clone());
                let got = (0..n)
                    .flat_map(|s| (0..n_actions).map(move |a| (s, a)))
                    .map(|(s, a)| soft.policy[t][(s, a)]);
                assert_close(got, expected, &format!("case {i} pi[{t}]"));
            }
            let start = DVector::from_vec(case.initial_state_dist.clone());
            let (per_step, discounted) =
                occupancy(&transition, &soft.policy, &start, case.discount);
            assert_eq!(per_step.len(), case.state_dist_per_t.len());
            for (t, (got, expected)) in per_step.iter().zip(&case.state_dist_per_t).enumerate() {
                assert_close(
                    got.iter().copied(),
                    expected.iter().copied(),
                    &format!("case {i} D[{t}]"),
                );
            }
            assert_close(
                discounted.iter().copied(),
                case.occupancy_discounted.iter().copied(),
                &format!("case {i} occupancy"),
            );
        }
    }
}
