//! The two passes of maximum-causal-entropy IRL (Ziebart 2010) on a finite horizon H, with a
//! state-only reward r(s):
//! backward, soft value iteration: Q_{H-1}(s, a) = r(s); Q_t(s, a) = r(s) + gamma sum_s' P(s'|s,a)
//! V_{t+1}(s'); V_t(s) = log sum_a exp Q_t(s, a); pi_t(a|s) = exp(Q_t(s, a) - V_t(s));
//! forward, occupancy: D_0 = mu_0, D_{t+1}(s') = sum_{s,a} D_t(s) pi_t(a|s) P(s'|s, a) for
//! t < H, and the discounted occupancy sum_{t=0}^{H} gamma^t D_t.
//! These are the conventions of the `imitation` library's `mce_partition_fh` and
//! `mce_occupancy_measures`.

use nalgebra::{DMatrix, DVector};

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

    pub fn n_states(&self) -> usize {
        self.n_states
    }

    pub fn n_actions(&self) -> usize {
        self.n_actions
    }

    fn of(&self, s: usize, a: usize) -> &[(usize, f64)] {
        &self.successors[s * self.n_actions + a]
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
    transition: &SparseTransitions,
    state_reward: &DVector<f64>,
    horizon: usize,
    gamma: f64,
) -> SoftValues {
    let (n_states, n_actions) = (transition.n_states, transition.n_actions);
    let mut values = vec![DVector::zeros(n_states); horizon];
    let mut policy = vec![DMatrix::zeros(n_states, n_actions); horizon];
    let mut q = vec![0.0; n_actions];
    for t in (0..horizon).rev() {
        let (now, later) = values.split_at_mut(t + 1);
        let next = later.first();
        for s in 0..n_states {
            for (a, q_a) in q.iter_mut().enumerate() {
                let expected: f64 = next.map_or(0.0, |v| {
                    transition.of(s, a).iter().map(|&(s2, p)| p * v[s2]).sum()
                });
                *q_a = state_reward[s] + gamma * expected;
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
    transition: &SparseTransitions,
    policy: &[DMatrix<f64>],
    start: &DVector<f64>,
    gamma: f64,
) -> (Vec<DVector<f64>>, DVector<f64>) {
    let mut per_step = vec![start.clone()];
    for pi_t in policy {
        let current = per_step.last().unwrap();
        let mut next = DVector::zeros(current.len());
        for s in (0..transition.n_states).filter(|&s| current[s] > 0.0) {
            for a in 0..transition.n_actions {
                let flow = current[s] * pi_t[(s, a)];
                for &(s2, p) in transition.of(s, a) {
                    next[s2] += flow * p;
                }
            }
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
