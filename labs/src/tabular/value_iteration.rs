//! Value iteration: repeat V <- max_a [r(s, a) + gamma sum_s' P(s'|s, a) V(s')] (the Bellman
//! optimality operator, a gamma-contraction) until the largest change is below a tolerance.

use super::mdp::TabularMdp;
use super::policy_evaluation::{SolveError, check_gamma};
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, PartialEq)]
pub struct OptimalSolution {
    pub values: DVector<f64>,
    pub q: DMatrix<f64>,
    /// A deterministic optimal policy (ties go to the first action).
    pub policy: DMatrix<f64>,
    pub iterations: usize,
}

pub fn value_iteration(
    mdp: &TabularMdp,
    gamma: f64,
    tolerance: f64,
    max_iterations: usize,
) -> Result<OptimalSolution, SolveError> {
    check_gamma(gamma)?;
    let mut values = DVector::zeros(mdp.n_states());
    for iteration in 1..=max_iterations {
        let q = mdp.q_from_values(&values, gamma);
        let next = DVector::from_fn(mdp.n_states(), |s, _| q.row(s).max());
        let change = (&next - &values).amax();
        values = next;
        if change < tolerance {
            let q = mdp.q_from_values(&values, gamma);
            let policy = TabularMdp::greedy_policy(&q);
            return Ok(OptimalSolution {
                values,
                q,
                policy,
                iterations: iteration,
            });
        }
    }
    Err(SolveError::Singular)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::{GridLayout, GridMap};

    #[test]
    fn cliff_optimum_walks_along_the_edge() {
        let layout = GridLayout::new(crate::env::maps::named("cliff").unwrap());
        let solution = value_iteration(&layout.model(), 1.0, 1e-10, 10_000).unwrap();
        let start = layout.state_at(3, 0).unwrap();
        // Up once, eleven steps right, down once: 13 steps at -1 each.
        assert!(
            (solution.values[start] + 13.0).abs() < 1e-9,
            "{}",
            solution.values[start]
        );
    }

    #[test]
    fn gamma_decides_between_the_near_small_goal_and_the_far_large_one() {
        let layout = GridLayout::new(crate::env::maps::named("two_goals").unwrap());
        let mdp = layout.model();
        let start = layout.state_at(2, 4).unwrap();
        let action_at = |gamma| {
            let solution = value_iteration(&mdp, gamma, 1e-12, 10_000).unwrap();
            (0..4)
                .find(|&a| solution.policy[(start, a)] == 1.0)
                .unwrap()
        };
        assert_eq!(action_at(0.5), 3, "impatient: left to the near goal");
        assert_ne!(action_at(0.95), 3, "patient: towards the far goal");
    }

    #[test]
    fn reports_failure_to_converge_instead_of_looping() {
        let mdp = GridLayout::new(GridMap::parse("slip = 0.5\nS....G").unwrap()).model();
        assert!(value_iteration(&mdp, 0.999_999, 1e-15, 3).is_err());
    }
}
