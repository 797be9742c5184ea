//! The two passes of maximum-causal-entropy IRL (Ziebart 2010) on a finite horizon H, with a
//! state-only reward r(s):
//! backward, soft value iteration: Q_{H-1}(s, a) = r(s); Q_t(s, a) = r(s) + gamma sum_s' P(s'|s,a)
//! V_{t+1}(s'); V_t(s) = log sum_a exp Q_t(s, a); pi_t(a|s) = exp(Q_t(s, a) - V_t(s));
//! forward, occupancy: D_0 = mu_0, D_{t+1}(s') = sum_{s,a} D_t(s) pi_t(a|s) P(s'|s, a) for
//! t < H, and the discounted occupancy sum_{t=0}^{H} gamma^t D_t.
//! These are the conventions of the `imitation` library's `mce_partition_fh` and
//! `mce_occupancy_measures`.

use nalgebra::{DMatrix, DVector};
use simdeez::math::SimdMathF64Core;
use simdeez::prelude::*;
use simdeez::simd_runtime_generate;

/// The dynamics both passes need, for every state at once. Per-action arrays are action-major:
/// entry a * |S| + s belongs to state s and action a, so each pass runs down contiguous columns.
pub trait Dynamics: Send + Sync {
    fn n_states(&self) -> usize;
    fn n_actions(&self) -> usize;
    /// One step of the backward pass: V_t into `value` and pi_t into `policy` from V_{t+1}
    /// (`later`; None at the last step, where Q = r).
    fn soft_backup(
        &self,
        reward: &[f64],
        gamma: f64,
        later: Option<&[f64]>,
        value: &mut [f64],
        policy: &mut [f64],
    );
    /// One step of the forward pass: `next[s']` += sum_{s, a} d(s) pi(a|s) P(s' | s, a).
    fn advance(&self, d: &[f64], policy: &[f64], next: &mut [f64]);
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

    fn soft_backup(
        &self,
        reward: &[f64],
        gamma: f64,
        later: Option<&[f64]>,
        value: &mut [f64],
        policy: &mut [f64],
    ) {
        // E_a(s) = sum_s' P(s'|s, a) V_{t+1}(s').
        let expected: Vec<f64> = match later {
            Some(v) => self
                .successors
                .iter()
                .map(|successors| successors.iter().map(|&(s2, p)| p * v[s2]).sum())
                .collect(),
            None => vec![0.0; self.successors.len()],
        };
        let backup = SoftBackup {
            reward,
            gamma,
            expected: &expected,
        };
        backup.write(value, policy);
    }

    fn advance(&self, d: &[f64], policy: &[f64], next: &mut [f64]) {
        let flow = policy
            .chunks_exact(self.n_states)
            .flat_map(|pi_a| pi_a.iter().zip(d));
        for ((&p_a, &d_s), successors) in flow.zip(&self.successors) {
            for &(s2, p) in successors {
                next[s2] += d_s * p_a * p;
            }
        }
    }
}

/// Slipping dynamics, as a gridworld's: with probability `slip` the chosen action is replaced
/// by one drawn uniformly from all of them, and an executed action leads to one state. So
/// P(taken | a) = slip / |A| + (1 - slip) [taken = a]: a part every action shares and a part
/// of its own, which lets the backup take one exponential a state instead of one an action.
#[derive(Debug, Clone, PartialEq)]
pub struct SlipDynamics {
    n_states: usize,
    n_actions: usize,
    /// At taken * n_states + s: the state the executed action leads to.
    next: Vec<usize>,
    slip: f64,
}

impl SlipDynamics {
    /// `next[s * |A| + taken]` is the state that executing `taken` in s leads to.
    pub fn new(next: Vec<usize>, n_actions: usize, slip: f64) -> Self {
        let n_states = next.len() / n_actions;
        SlipDynamics {
            n_states,
            n_actions,
            next: (0..next.len())
                .map(|i| next[(i % n_states) * n_actions + i / n_states])
                .collect(),
            slip,
        }
    }

    fn reached_by(&self, taken: usize) -> &[usize] {
        &self.next[taken * self.n_states..(taken + 1) * self.n_states]
    }

    /// (slip / |A|, 1 - slip): the probability any action is executed, and what the chosen one
    /// adds to it.
    fn shared_and_own(&self) -> (f64, f64) {
        (self.slip / self.n_actions as f64, 1.0 - self.slip)
    }
}

/// The exponent unit of `SlipBackup`'s scaled exponentials: e^L = 2^512, so a scale of 2^-512
/// is exact and nothing in [1, 2^512) overflows when four are added.
const SCALE_EXPONENT: f64 = 512.0 * std::f64::consts::LN_2;

impl Dynamics for SlipDynamics {
    fn n_states(&self) -> usize {
        self.n_states
    }

    fn n_actions(&self) -> usize {
        self.n_actions
    }

    fn soft_backup(
        &self,
        reward: &[f64],
        gamma: f64,
        later: Option<&[f64]>,
        value: &mut [f64],
        policy: &mut [f64],
    ) {
        let zeros;
        let later = match later {
            Some(v) => v,
            None => {
                zeros = vec![0.0; self.n_states];
                &zeros
            }
        };
        SlipBackup::new(self, gamma, later).write(reward, value, policy);
    }

    /// The mass executed as `taken` from s is d(s) (shared + own pi(taken|s)), since the
    /// policy's probabilities add up to 1.
    fn advance(&self, d: &[f64], policy: &[f64], next: &mut [f64]) {
        let (shared, own) = self.shared_and_own();
        for (taken, pi_taken) in policy.chunks_exact(self.n_states).enumerate() {
            let reached = self.reached_by(taken);
            for ((&s2, &d_s), &p) in reached.iter().zip(d).zip(pi_taken) {
                next[s2] += d_s * (shared + own * p);
            }
        }
    }
}

/// One backward step under slips. With P(taken | a) = shared + own [taken = a],
/// Q(s, a) = r(s) + gamma shared sum_k V(n_k(s)) + gamma own V(n_a(s)), where n_k(s) is where
/// executing k leads: only the last term depends on a. So pi(a|s) is the softmax of
/// u(n_a(s)) with u = gamma own V, and exp(u) is taken once a state, not once an action.
/// exp(u) would overflow, so each state keeps u = K L + f with K an integer and f in [0, L):
/// the exponential e^f and the count K. Among a state's successors the largest K is kept
/// whole, one less is scaled by e^-L = 2^-512, and anything smaller is below 2^-512 of the
/// largest term and counts as 0. The log-sum-exp is then max u + log(sum / largest term), so
/// the logarithm is taken of a number in [1, |A|], where it is most precise.
struct SlipBackup<'a> {
    dynamics: &'a SlipDynamics,
    /// gamma shared and gamma own.
    gamma_shared: f64,
    gamma_own: f64,
    /// V_{t+1}, K and e^f of every state, side by side since a backup reads them together.
    successor: Vec<[f64; 3]>,
}

impl<'a> SlipBackup<'a> {
    fn new(dynamics: &'a SlipDynamics, gamma: f64, later: &[f64]) -> Self {
        let (shared, own) = dynamics.shared_and_own();
        let (mut count, mut scaled_exp) = (vec![0.0; later.len()], vec![0.0; later.len()]);
        split_exponents(later, gamma * own, &mut count, &mut scaled_exp);
        let successor = (later.iter().zip(&count).zip(&scaled_exp))
            .map(|((&v, &k), &e)| [v, k, e])
            .collect();
        SlipBackup {
            dynamics,
            gamma_shared: gamma * shared,
            gamma_own: gamma * own,
            successor,
        }
    }

    fn write(&self, reward: &[f64], value: &mut [f64], policy: &mut [f64]) {
        assert!(self.dynamics.n_actions <= MAX_ACTIONS);
        slip_backup(self, reward, value, policy);
    }

    /// Each successor's V, K and e^f for the states in `chunk`, copied into contiguous rows
    /// so that vectors load whole rows (a vector assembled lane by lane stalls on its stores).
    fn gather(&self, chunk: std::ops::Range<usize>, rows: &mut [[[f64; CHUNK]; 3]]) {
        for (taken, [later, count, term]) in rows.iter_mut().enumerate() {
            let reached = &self.dynamics.reached_by(taken)[chunk.clone()];
            for (i, &s) in reached.iter().enumerate() {
                [later[i], count[i], term[i]] = self.successor[s];
            }
        }
    }
}

simd_runtime_generate!(
    /// K = floor(u / L) and e^(u - K L) for u = scale v.
    fn split_exponents(v: &[f64], scale: f64, count: &mut [f64], scaled_exp: &mut [f64]) {
        let (unit, scale) = (S::Vf64::set1(SCALE_EXPONENT), S::Vf64::set1(scale));
        for first in (0..v.len()).step_by(S::Vf64::WIDTH) {
            let u = scale * S::Vf64::load_from_slice(&v[first..]);
            let k = (u / unit).floor();
            k.copy_to_slice(&mut count[first..]);
            (u - k * unit)
                .exp_u35()
                .copy_to_slice(&mut scaled_exp[first..]);
        }
    }
);

simd_runtime_generate!(
    fn slip_backup(backup: &SlipBackup<'_>, reward: &[f64], value: &mut [f64], policy: &mut [f64]) {
        let dynamics = backup.dynamics;
        let (n, n_actions) = (dynamics.n_states, dynamics.n_actions);
        let (gamma_shared, gamma_own) = (
            S::Vf64::set1(backup.gamma_shared),
            S::Vf64::set1(backup.gamma_own),
        );
        let (one, zero, below) = (
            S::Vf64::set1(1.0),
            S::Vf64::zeroes(),
            S::Vf64::set1(2f64.powi(-512)),
        );
        let mut rows = vec![[[0.0; CHUNK]; 3]; n_actions];
        for chunk in (0..n).step_by(CHUNK) {
            let end = (chunk + CHUNK).min(n);
            backup.gather(chunk..end, &mut rows);
            for first in (chunk..end).step_by(S::Vf64::WIDTH) {
                let lanes = first - chunk..end - chunk;
                let load = |row: &[f64; CHUNK]| S::Vf64::load_from_slice(&row[lanes.clone()]);
                let (mut later_sum, mut later_max) = (zero, S::Vf64::set1(f64::MIN));
                let mut top = S::Vf64::set1(f64::MIN);
                for [later, count, _] in &rows {
                    later_sum += load(later);
                    later_max = later_max.max(load(later));
                    top = top.max(load(count));
                }
                let mut terms = [zero; MAX_ACTIONS];
                let (mut total, mut largest) = (zero, zero);
                for (t, [_, count, term]) in terms.iter_mut().zip(&rows) {
                    let k = load(count);
                    let one_less = k.cmp_eq(top - one).blendv(zero, below);
                    let scale = k.cmp_eq(top).blendv(one_less, one);
                    *t = load(term) * scale;
                    total += *t;
                    largest = largest.max(*t);
                }
                let log_sum_exp = gamma_own * later_max + (total / largest).ln_u35();
                let v = S::Vf64::load_from_slice(&reward[first..end])
                    + gamma_shared * later_sum
                    + log_sum_exp;
                v.copy_to_slice(&mut value[first..end]);
                let inverse = one / total;
                for (a, &t) in terms[..n_actions].iter().enumerate() {
                    (t * inverse).copy_to_slice(&mut policy[a * n + first..a * n + end]);
                }
            }
        }
    }
);

/// States a backup gathers at once: few enough that the rows stay in the first-level cache.
const CHUNK: usize = 64;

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
    for t in (0..horizon).rev() {
        let (now, later) = values.split_at_mut(t + 1);
        dynamics.soft_backup(
            state_reward.as_slice(),
            gamma,
            later.first().map(|v| v.as_slice()),
            now[t].as_mut_slice(),
            policy[t].as_mut_slice(),
        );
    }
    SoftValues { values, policy }
}

/// One step of the backward pass: Q(s, a) = r(s) + gamma E_a(s), V(s) = log sum_a exp Q(s, a)
/// and pi(a|s) = exp(Q(s, a) - V(s)), a vector of states at a time (the exponentials dominate
/// the pass, and a vector of them costs little more than one).
struct SoftBackup<'a> {
    reward: &'a [f64],
    gamma: f64,
    expected: &'a [f64],
}

/// The most actions a backup holds on the stack (a gridworld has 4).
const MAX_ACTIONS: usize = 8;

impl SoftBackup<'_> {
    fn write(&self, value: &mut [f64], policy: &mut [f64]) {
        assert!(self.expected.len() / self.reward.len() <= MAX_ACTIONS);
        soft_backup(self, value, policy);
    }
}

simd_runtime_generate!(
    fn soft_backup(backup: &SoftBackup<'_>, value: &mut [f64], policy: &mut [f64]) {
        let n = backup.reward.len();
        let n_actions = backup.expected.len() / n;
        let (gamma, one) = (S::Vf64::set1(backup.gamma), S::Vf64::set1(1.0));
        let mut q = [S::Vf64::zeroes(); MAX_ACTIONS];
        for first in (0..n).step_by(S::Vf64::WIDTH) {
            let reward = S::Vf64::load_from_slice(&backup.reward[first..]);
            for (a, q_a) in q[..n_actions].iter_mut().enumerate() {
                let expected = &backup.expected[a * n + first..(a + 1) * n];
                *q_a = reward + gamma * S::Vf64::load_from_slice(expected);
            }
            // Shifted by the largest Q so nothing overflows; pi is each shifted exponential
            // over their sum, which lies in [1, |A|].
            let max = q[1..n_actions].iter().fold(q[0], |m, &x| m.max(x));
            let mut total = S::Vf64::zeroes();
            for q_a in &mut q[..n_actions] {
                *q_a = (*q_a - max).exp_u35();
                total += *q_a;
            }
            (max + total.ln_u35()).copy_to_slice(&mut value[first..]);
            let inverse = one / total;
            for (a, &e) in q[..n_actions].iter().enumerate() {
                (e * inverse).copy_to_slice(&mut policy[a * n + first..(a + 1) * n]);
            }
        }
    }
);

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
    for pi_t in policy {
        let mut next = DVector::zeros(n);
        let current = per_step.last().unwrap().as_slice();
        dynamics.advance(current, pi_t.as_slice(), next.as_mut_slice());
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

    /// Rewards in the hundreds make e^u overflow many times over, so neighbours' exponentials
    /// are often kept in different units: the scaled exponentials must still give the model's
    /// values to the last few digits, and its policy.
    #[test]
    fn slip_dynamics_keep_their_precision_where_exponentials_overflow() {
        use crate::env::gridworld::{GridLayout, GridMap};
        let layout = GridLayout::new(GridMap::parse("slip = 0.2\nS...\n.#..\n...G\n").unwrap());
        let sparse = SparseTransitions::from_dense(&layout.model().transition);
        let reward = DVector::from_fn(layout.n_states(), |s, _| 400.0 + 3.0 * (s as f64).sin());
        let (a, b) = (
            soft_value_iteration(&sparse, &reward, 30, 1.0),
            soft_value_iteration(&layout.slip_dynamics(), &reward, 30, 1.0),
        );
        assert!(b.values[0].amin() > 20.0 * SCALE_EXPONENT);
        for t in 0..30 {
            let scale = a.values[t].amax();
            assert!(
                (&a.values[t] - &b.values[t]).amax() < 1e-13 * scale,
                "V[{t}]"
            );
            assert!((&a.policy[t] - &b.policy[t]).amax() < 1e-12, "pi[{t}]");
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
