//! The two passes of maximum-causal-entropy IRL (Ziebart 2010) on a finite horizon H, with a
//! state-only reward r(s):
//! backward, soft value iteration: Q_{H-1}(s, a) = r(s); Q_t(s, a) = r(s) + gamma sum_s' P(s'|s,a)
//! V_{t+1}(s'); V_t(s) = log sum_a exp Q_t(s, a); pi_t(a|s) = exp(Q_t(s, a) - V_t(s));
//! forward, occupancy: D_0 = mu_0, D_{t+1}(s') = sum_{s,a} D_t(s) pi_t(a|s) P(s'|s, a) for
//! t < H, and the discounted occupancy sum_{t=0}^{H} gamma^t D_t.
//! These are the conventions of the `imitation` library's `mce_partition_fh` and
//! `mce_occupancy_measures`.

use nalgebra::{DMatrix, DVector};
use wide::f64x4;

/// The dynamics both passes need, for every state at once. Per-action arrays are action-major:
/// entry a * |S| + s belongs to state s and action a, so each pass runs down contiguous columns.
pub trait Dynamics: Send + Sync {
    fn n_states(&self) -> usize;
    fn n_actions(&self) -> usize;
    /// `expected[a * |S| + s]` = sum_s' P(s' | s, a) v(s').
    fn expected_next(&self, v: &[f64], expected: &mut [f64]);
    /// `out[s']` += sum_{s, a} flow[a * |S| + s] P(s' | s, a).
    fn spread(&self, flow: &[f64], out: &mut [f64]);
}

/// P(s' | s, a) kept, for each (state, action), as its few successors: a gridworld step reaches
/// at most five states, so both passes cost |S| |A| times a handful, not |S|^2 |A|.
#[derive(Debug, Clone, PartialEq)]
pub struct SparseTransitions {
    n_states: usize,
    n_actions: usize,
    /// At a * n_states + s: (s', P(s' | s, a)) for every s' with P > 0.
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
                    successors[a * n_states + s].push((next, p));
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

    fn expected_next(&self, v: &[f64], expected: &mut [f64]) {
        for (e, successors) in expected.iter_mut().zip(&self.successors) {
            *e = successors.iter().map(|&(s2, p)| p * v[s2]).sum();
        }
    }

    fn spread(&self, flow: &[f64], out: &mut [f64]) {
        for (&f, successors) in flow.iter().zip(&self.successors) {
            for &(s2, p) in successors {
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
    n_states: usize,
    n_actions: usize,
    /// At taken * n_states + s: the state the executed action leads to.
    next: Vec<usize>,
    /// At a * n_actions + taken: P(taken | a).
    mixing: Vec<f64>,
}

impl SlipDynamics {
    /// `next[s * |A| + taken]` is the state that executing `taken` in s leads to.
    pub fn new(next: Vec<usize>, mixing: &DMatrix<f64>) -> Self {
        let n_actions = mixing.nrows();
        let n_states = next.len() / n_actions;
        SlipDynamics {
            n_states,
            n_actions,
            next: (0..next.len())
                .map(|i| next[(i % n_states) * n_actions + i / n_states])
                .collect(),
            mixing: (0..n_actions * n_actions)
                .map(|i| mixing[(i / n_actions, i % n_actions)])
                .collect(),
        }
    }

    fn reached_by(&self, taken: usize) -> &[usize] {
        &self.next[taken * self.n_states..(taken + 1) * self.n_states]
    }
}

impl Dynamics for SlipDynamics {
    fn n_states(&self) -> usize {
        self.n_states
    }

    fn n_actions(&self) -> usize {
        self.n_actions
    }

    fn expected_next(&self, v: &[f64], expected: &mut [f64]) {
        expected.fill(0.0);
        let mut reached = vec![0.0; self.n_states];
        for taken in 0..self.n_actions {
            for (r, &s2) in reached.iter_mut().zip(self.reached_by(taken)) {
                *r = v[s2];
            }
            for (a, e_a) in expected.chunks_exact_mut(self.n_states).enumerate() {
                let m = self.mixing[a * self.n_actions + taken];
                for (e, r) in e_a.iter_mut().zip(&reached) {
                    *e += m * r;
                }
            }
        }
    }

    fn spread(&self, flow: &[f64], out: &mut [f64]) {
        let mut executed = vec![0.0; self.n_states];
        for taken in 0..self.n_actions {
            executed.fill(0.0);
            for (a, flow_a) in flow.chunks_exact(self.n_states).enumerate() {
                let m = self.mixing[a * self.n_actions + taken];
                for (x, f) in executed.iter_mut().zip(flow_a) {
                    *x += m * f;
                }
            }
            for (&x, &s2) in executed.iter().zip(self.reached_by(taken)) {
                out[s2] += x;
            }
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
    // Built one by one rather than cloned, so each is allocated zeroed, not copied.
    let mut values: Vec<_> = (0..horizon).map(|_| DVector::zeros(n_states)).collect();
    let mut policy: Vec<_> = (0..horizon)
        .map(|_| DMatrix::zeros(n_states, n_actions))
        .collect();
    let mut expected = vec![0.0; n_states * n_actions];
    for t in (0..horizon).rev() {
        let (now, later) = values.split_at_mut(t + 1);
        match later.first() {
            Some(next) => dynamics.expected_next(next.as_slice(), &mut expected),
            None => expected.fill(0.0),
        }
        let backup = SoftBackup {
            reward: state_reward.as_slice(),
            gamma,
            expected: &expected,
        };
        backup.write(now[t].as_mut_slice(), policy[t].as_mut_slice());
    }
    SoftValues { values, policy }
}

/// One step of the backward pass: Q(s, a) = r(s) + gamma E_a(s), V(s) = log sum_a exp Q(s, a)
/// and pi(a|s) = exp(Q(s, a) - V(s)), four states at a time (the exponentials dominate the
/// pass, and a vector of them costs little more than one).
struct SoftBackup<'a> {
    reward: &'a [f64],
    gamma: f64,
    expected: &'a [f64],
}

/// The most actions a backup holds on the stack (a gridworld has 4).
const MAX_ACTIONS: usize = 8;
const LANES: usize = 4;

impl SoftBackup<'_> {
    fn write(&self, value: &mut [f64], policy: &mut [f64]) {
        let n = self.reward.len();
        let n_actions = self.expected.len() / n;
        assert!(n_actions <= MAX_ACTIONS, "{n_actions} actions");
        let gamma = f64x4::splat(self.gamma);
        let mut q = [f64x4::ZERO; MAX_ACTIONS];
        for first in (0..n).step_by(LANES) {
            let reward = lanes(self.reward, first);
            for (a, q_a) in q[..n_actions].iter_mut().enumerate() {
                *q_a = reward + gamma * lanes(&self.expected[a * n..(a + 1) * n], first);
            }
            // Shifted by the largest Q so nothing overflows; pi is each shifted exponential
            // over their sum.
            let max = q[1..n_actions].iter().fold(q[0], |m, &x| m.max(x));
            let mut total = f64x4::ZERO;
            for q_a in &mut q[..n_actions] {
                *q_a = (*q_a - max).exp();
                total += *q_a;
            }
            set_lanes(value, first, max + total.ln());
            let inverse = f64x4::ONE / total;
            for (a, &e) in q[..n_actions].iter().enumerate() {
                set_lanes(&mut policy[a * n..(a + 1) * n], first, e * inverse);
            }
        }
    }
}

/// The four entries from `first` on, zero past the end.
fn lanes(slice: &[f64], first: usize) -> f64x4 {
    if let Some(&four) = slice[first..].first_chunk::<LANES>() {
        return f64x4::from(four);
    }
    let mut four = [0.0; LANES];
    let end = slice.len().min(first + LANES);
    four[..end - first].copy_from_slice(&slice[first..end]);
    f64x4::from(four)
}

fn set_lanes(slice: &mut [f64], first: usize, four: f64x4) {
    if let Some(whole) = slice[first..].first_chunk_mut::<LANES>() {
        *whole = four.to_array();
        return;
    }
    let end = slice.len().min(first + LANES);
    slice[first..end].copy_from_slice(&four.to_array()[..end - first]);
}

/// The forward pass: the state distribution at each of the H + 1 time steps, and their
/// gamma-discounted sum.
pub fn occupancy(
    dynamics: &dyn Dynamics,
    policy: &[DMatrix<f64>],
    start: &DVector<f64>,
    gamma: f64,
) -> (Vec<DVector<f64>>, DVector<f64>) {
    let n = dynamics.n_states();
    let mut per_step = vec![start.clone()];
    let mut flow = vec![0.0; n * dynamics.n_actions()];
    for pi_t in policy {
        let current = per_step.last().unwrap().as_slice();
        for (flow_a, pi_a) in flow
            .chunks_exact_mut(n)
            .zip(pi_t.as_slice().chunks_exact(n))
        {
            for ((f, &p), &d) in flow_a.iter_mut().zip(pi_a).zip(current) {
                *f = d * p;
            }
        }
        let mut next = DVector::zeros(n);
        dynamics.spread(&flow, next.as_mut_slice());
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
