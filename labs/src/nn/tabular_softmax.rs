//! The tabular softmax policy pi(a|s) = exp(theta_sa) / sum_b exp(theta_sb): one logit per state
//! and action, the policy class of the exact gridworld labs. Its exact policy gradient follows
//! from the policy gradient theorem: dJ/dtheta_sa = sum_t gamma^t P(s_t = s) pi(a|s) A^pi(s, a).

use super::categorical::log_softmax;
use crate::tabular::mdp::TabularMdp;
use crate::tabular::policy_evaluation::{SolveError, advantages, discounted_visits};
use nalgebra::DMatrix;

#[derive(Debug, Clone, PartialEq)]
pub struct TabularSoftmax {
    /// theta, |S| x |A|.
    pub logits: DMatrix<f64>,
}

impl TabularSoftmax {
    /// All logits zero: the uniform policy.
    pub fn uniform(n_states: usize, n_actions: usize) -> Self {
        TabularSoftmax {
            logits: DMatrix::zeros(n_states, n_actions),
        }
    }

    /// The policy as an |S| x |A| matrix of probabilities.
    pub fn probabilities(&self) -> DMatrix<f64> {
        let mut probs = self.logits.clone();
        let mut row = vec![0.0; self.logits.ncols()];
        for s in 0..self.logits.nrows() {
            let z: Vec<f64> = self.logits.row(s).iter().copied().collect();
            log_softmax(&z, z.len(), &mut row);
            probs
                .row_mut(s)
                .iter_mut()
                .zip(&row)
                .for_each(|(p, &lp)| *p = lp.exp());
        }
        probs
    }

    /// J(theta) = mu_0 . V^pi, computed exactly.
    pub fn objective(&self, mdp: &TabularMdp, gamma: f64) -> Result<f64, SolveError> {
        let values =
            crate::tabular::policy_evaluation::evaluate(mdp, &self.probabilities(), gamma)?;
        Ok(mdp.start.dot(&values))
    }

    /// dJ/dtheta, exactly, by the policy gradient theorem.
    pub fn exact_gradient(&self, mdp: &TabularMdp, gamma: f64) -> Result<DMatrix<f64>, SolveError> {
        let policy = self.probabilities();
        let visits = discounted_visits(mdp, &policy, gamma)?;
        let advantage = advantages(mdp, &policy, gamma)?;
        Ok(DMatrix::from_fn(policy.nrows(), policy.ncols(), |s, a| {
            visits[s] * policy[(s, a)] * advantage[(s, a)]
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::{GridLayout, GridMap};

    #[test]
    fn exact_gradient_matches_finite_differences_of_the_objective() {
        let mdp = GridLayout::new(GridMap::parse("slip = 0.2\nS..\n.#X\n..G").unwrap()).model();
        let mut policy = TabularSoftmax::uniform(mdp.n_states(), 4);
        policy.logits = DMatrix::from_fn(mdp.n_states(), 4, |s, a| {
            ((s * 3 + a * 5) % 7) as f64 * 0.2 - 0.5
        });
        let gamma = 0.9;
        let grad = policy.exact_gradient(&mdp, gamma).unwrap();
        let h = 1e-6;
        for s in 0..mdp.n_states() {
            for a in 0..4 {
                let (mut plus, mut minus) = (policy.clone(), policy.clone());
                plus.logits[(s, a)] += h;
                minus.logits[(s, a)] -= h;
                let numeric = (plus.objective(&mdp, gamma).unwrap()
                    - minus.objective(&mdp, gamma).unwrap())
                    / (2.0 * h);
                let analytic = grad[(s, a)];
                let rel = (analytic - numeric).abs() / (analytic.abs() + numeric.abs()).max(1e-8);
                assert!(
                    rel < 1e-4 || (analytic - numeric).abs() < 1e-9,
                    "({s},{a}): {analytic} vs {numeric}"
                );
            }
        }
        assert!(grad.amax() > 1e-3);
    }

    #[test]
    fn probabilities_are_rows_of_a_softmax() {
        let mut policy = TabularSoftmax::uniform(2, 3);
        policy.logits[(1, 2)] = 2f64.ln();
        let probs = policy.probabilities();
        assert!((probs[(0, 0)] - 1.0 / 3.0).abs() < 1e-12);
        assert!((probs[(1, 2)] - 0.5).abs() < 1e-12 && (probs[(1, 0)] - 0.25).abs() < 1e-12);
    }
}
