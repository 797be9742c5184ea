//! A finite MDP given explicitly: P[a][(s, s')], expected reward r(s, a), start distribution
//! mu_0 and a terminal mask. Policies are |S| x |A| matrices of action probabilities.

use nalgebra::{DMatrix, DVector};
use rand::distr::Distribution;
use rand::distr::weighted::WeightedIndex;

#[derive(Debug, Clone, PartialEq)]
pub struct TabularMdp {
    /// One |S| x |S| matrix per action: `transition[a][(s, s2)] = P(s2 | s, a)`.
    pub transition: Vec<DMatrix<f64>>,
    /// Expected immediate reward r(s, a), |S| x |A|.
    pub reward: DMatrix<f64>,
    pub start: DVector<f64>,
    /// Terminal states are absorbing and pay nothing; their value is 0 by definition.
    pub terminal: Vec<bool>,
}

impl TabularMdp {
    pub fn n_states(&self) -> usize {
        self.start.len()
    }

    pub fn n_actions(&self) -> usize {
        self.transition.len()
    }

    /// P_pi(s, s') = sum_a pi(a|s) P(s'|s, a), with terminal rows zeroed so values there are 0.
    pub fn policy_transition(&self, policy: &DMatrix<f64>) -> DMatrix<f64> {
        let n = self.n_states();
        let mut p_pi = DMatrix::zeros(n, n);
        for (a, p_a) in self.transition.iter().enumerate() {
            // The weight of row s, so that the loop runs down nalgebra's contiguous columns.
            let weights: Vec<f64> = (0..n)
                .map(|s| {
                    if self.terminal[s] {
                        0.0
                    } else {
                        policy[(s, a)]
                    }
                })
                .collect();
            let columns = p_pi.as_mut_slice().chunks_exact_mut(n);
            for (column, p_column) in columns.zip(p_a.as_slice().chunks_exact(n)) {
                for ((acc, &p), &w) in column.iter_mut().zip(p_column).zip(&weights) {
                    *acc += w * p;
                }
            }
        }
        p_pi
    }

    /// r_pi(s) = sum_a pi(a|s) r(s, a).
    pub fn policy_reward(&self, policy: &DMatrix<f64>) -> DVector<f64> {
        DVector::from_fn(self.n_states(), |s, _| {
            (0..self.n_actions())
                .map(|a| policy[(s, a)] * self.reward[(s, a)])
                .sum()
        })
    }

    /// Q(s, a) = r(s, a) + gamma sum_s' P(s'|s, a) V(s'), zero in terminal states.
    pub fn q_from_values(&self, values: &DVector<f64>, gamma: f64) -> DMatrix<f64> {
        let mut q = self.reward.clone();
        for (a, p_a) in self.transition.iter().enumerate() {
            let expected_next = p_a * values;
            for s in 0..self.n_states() {
                q[(s, a)] = if self.terminal[s] {
                    0.0
                } else {
                    q[(s, a)] + gamma * expected_next[s]
                };
            }
        }
        q
    }

    pub fn uniform_policy(&self) -> DMatrix<f64> {
        DMatrix::from_element(
            self.n_states(),
            self.n_actions(),
            1.0 / self.n_actions() as f64,
        )
    }

    /// The deterministic policy that picks, in each state, the first action of largest Q.
    pub fn greedy_policy(q: &DMatrix<f64>) -> DMatrix<f64> {
        let mut policy = DMatrix::zeros(q.nrows(), q.ncols());
        for s in 0..q.nrows() {
            let best = (0..q.ncols()).fold(0, |best, a| {
                if q[(s, a)] > q[(s, best)] + 1e-12 {
                    a
                } else {
                    best
                }
            });
            policy[(s, best)] = 1.0;
        }
        policy
    }
}

/// Each (state, action)'s possible next states and their probabilities, so that sampling a
/// step costs the few successors, not a scan of a dense |S|-long row.
pub struct Successors {
    n_actions: usize,
    /// Per state * n_actions + action: the next states, and a sampler over their probabilities
    /// (None where nothing follows: terminal states).
    lists: Vec<Option<(Vec<usize>, WeightedIndex<f64>)>>,
}

impl Successors {
    pub fn of(mdp: &TabularMdp) -> Self {
        let (n, n_actions) = (mdp.n_states(), mdp.n_actions());
        let mut nonzero = vec![(Vec::new(), Vec::new()); n * n_actions];
        for (a, p_a) in mdp.transition.iter().enumerate() {
            for (next, column) in p_a.as_slice().chunks_exact(n).enumerate() {
                for (s, &p) in column.iter().enumerate().filter(|&(_, &p)| p > 0.0) {
                    let (states, probabilities) = &mut nonzero[s * n_actions + a];
                    states.push(next);
                    probabilities.push(p);
                }
            }
        }
        let lists = nonzero
            .into_iter()
            .map(|(states, probabilities)| {
                WeightedIndex::new(probabilities)
                    .ok()
                    .map(|index| (states, index))
            })
            .collect();
        Successors { n_actions, lists }
    }

    /// A next state of (state, action); a state with no successor stays where it is.
    pub fn sample(&self, state: usize, action: usize, rng: &mut crate::Rng) -> usize {
        match &self.lists[state * self.n_actions + action] {
            Some((states, index)) => states[index.sample(rng)],
            None => state,
        }
    }
}
