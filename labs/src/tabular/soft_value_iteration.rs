//! The two passes of maximum-causal-entropy IRL (Ziebart 2010) on a finite horizon H, with a
//! state-only reward r(s):
//! backward, soft value iteration: Q_{H-1}(s, a) = r(s); Q_t(s, a) = r(s) + gamma sum_s' P(s'|s,a)
//! V_{t+1}(s'); V_t(s) = log sum_a exp Q_t(s, a); pi_t(a|s) = exp(Q_t(s, a) - V_t(s));
//! forward, occupancy: D_0 = mu_0, D_{t+1}(s') = sum_{s,a} D_t(s) pi_t(a|s) P(s'|s, a) for
//! t < H, and the discounted occupancy sum_{t=0}^{H} gamma^t D_t.
//! These are the conventions of the `imitation` library's `mce_partition_fh` and
//! `mce_occupancy_measures`.

use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, PartialEq)]
pub struct SoftValues {
    /// `values[t][s]` = V_t(s), t in 0..H.
    pub values: Vec<DVector<f64>>,
    /// `policy[t][(s, a)]` = pi_t(a|s), t in 0..H.
    pub policy: Vec<DMatrix<f64>>,
}

fn log_sum_exp(row: impl Iterator<Item = f64> + Clone) -> f64 {
    let max = row.clone().fold(f64::NEG_INFINITY, f64::max);
    max + row.map(|q| (q - max).exp()).sum::<f64>().ln()
}

/// The backward pass: soft (log-sum-exp) Bellman backups from the horizon down to t = 0.
pub fn soft_value_iteration(
    transition: &[DMatrix<f64>],
    state_reward: &DVector<f64>,
    horizon: usize,
    gamma: f64,
) -> SoftValues {
    let (n_states, n_actions) = (state_reward.len(), transition.len());
    let mut values = vec![DVector::zeros(n_states); horizon];
    let mut policy = vec![DMatrix::zeros(n_states, n_actions); horizon];
    for t in (0..horizon).rev() {
        let mut q = DMatrix::from_fn(n_states, n_actions, |s, _| state_reward[s]);
        if t + 1 < horizon {
            for (a, p_a) in transition.iter().enumerate() {
                let next = p_a * &values[t + 1];
                q.column_mut(a).axpy(gamma, &next, 1.0);
            }
        }
        for s in 0..n_states {
            let v = log_sum_exp(q.row(s).iter().copied());
            values[t][s] = v;
            for a in 0..n_actions {
                policy[t][(s, a)] = (q[(s, a)] - v).exp();
            }
        }
    }
    SoftValues { values, policy }
}

/// The forward pass: the state distribution at each of the H + 1 time steps, and their
/// gamma-discounted sum.
pub fn occupancy(
    transition: &[DMatrix<f64>],
    policy: &[DMatrix<f64>],
    start: &DVector<f64>,
    gamma: f64,
) -> (Vec<DVector<f64>>, DVector<f64>) {
    let mut per_step = vec![start.clone()];
    for pi_t in policy {
        let current = per_step.last().unwrap();
        let mut next = DVector::zeros(current.len());
        for (a, p_a) in transition.iter().enumerate() {
            let flow = current.component_mul(&pi_t.column(a));
            next += p_a.tr_mul(&flow);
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
