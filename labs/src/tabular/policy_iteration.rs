//! Policy iteration (Howard 1960): evaluate the policy exactly, act greedily on its Q, repeat
//! until the policy no longer changes. Terminates in finitely many steps for gamma < 1.

use super::mdp::TabularMdp;
use super::policy_evaluation::{SolveError, evaluate};
use super::value_iteration::OptimalSolution;

pub fn policy_iteration(
    mdp: &TabularMdp,
    gamma: f64,
    max_iterations: usize,
) -> Result<OptimalSolution, SolveError> {
    let mut policy = mdp.uniform_policy();
    for iteration in 1..=max_iterations {
        let values = evaluate(mdp, &policy, gamma)?;
        let q = mdp.q_from_values(&values, gamma);
        let already_greedy =
            (0..mdp.n_states()).all(|s| q.row(s).dot(&policy.row(s)) >= q.row(s).max() - 1e-10);
        let greedy = TabularMdp::greedy_policy(&q);
        if already_greedy {
            return Ok(OptimalSolution {
                values,
                q,
                policy: greedy,
                iterations: iteration,
            });
        }
        policy = greedy;
    }
    Err(SolveError::Singular)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::GridLayout;
    use crate::env::maps;
    use crate::tabular::value_iteration::value_iteration;

    #[test]
    fn agrees_with_value_iteration_on_every_shipped_map() {
        for name in maps::NAMES {
            let mut map = maps::named(name).unwrap();
            map.slip = 0.2;
            let mdp = GridLayout::new(map).model();
            let by_policy = policy_iteration(&mdp, 0.95, 1000).unwrap();
            let by_value = value_iteration(&mdp, 0.95, 1e-12, 100_000).unwrap();
            let gap = (&by_policy.values - &by_value.values).amax();
            assert!(gap < 1e-8, "{name}: values differ by {gap}");
            // Each method's policy is optimal for the other's values.
            let value_of_pi_policy = evaluate(&mdp, &by_policy.policy, 0.95).unwrap();
            assert!(
                (&value_of_pi_policy - &by_value.values).amax() < 1e-8,
                "{name}"
            );
        }
    }
}
