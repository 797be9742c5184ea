//! A finite MDP given explicitly: P(s' | s, a) as each (state, action)'s few successors,
//! expected reward r(s, a), start distribution mu_0 and a terminal mask. Policies are
//! |S| x |A| matrices of action probabilities.

use nalgebra::{DMatrix, DVector};
use rand::distr::Distribution;
use rand::distr::weighted::WeightedIndex;

#[derive(Debug, Clone, PartialEq)]
pub struct TabularMdp {
    pub transition: SparseTransitions,
    /// Expected immediate reward r(s, a), |S| x |A|.
    pub reward: DMatrix<f64>,
    pub start: DVector<f64>,
    /// Terminal states are absorbing and pay nothing; their value is 0 by definition.
    pub terminal: Vec<bool>,
}

/// P(s' | s, a) kept, for each (state, action), as its few successors: a gridworld step reaches
/// at most five states, so a pass over the dynamics costs |S| |A| times a handful, not
/// |S|^2 |A|.
#[derive(Debug, Clone, PartialEq)]
pub struct SparseTransitions {
    n_states: usize,
    n_actions: usize,
    /// At a * n_states + s: (s', P(s' | s, a)) for every s' with P > 0, in order of s'.
    successors: Vec<Vec<(usize, f64)>>,
}

impl SparseTransitions {
    /// From each (state, action)'s successors, listed at `a * n_states + s`.
    pub fn new(n_states: usize, n_actions: usize, mut successors: Vec<Vec<(usize, f64)>>) -> Self {
        assert_eq!(
            successors.len(),
            n_states * n_actions,
            "a list per (state, action)"
        );
        for list in &mut successors {
            list.retain(|&(_, p)| p > 0.0);
            list.sort_by_key(|&(next, _)| next);
        }
        SparseTransitions {
            n_states,
            n_actions,
            successors,
        }
    }

    /// From one |S| x |S| matrix per action, `transition[a][(s, s')]`: MDPs written out by hand.
    #[cfg(test)]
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
        SparseTransitions::new(n_states, n_actions, successors)
    }

    pub fn n_states(&self) -> usize {
        self.n_states
    }

    pub fn n_actions(&self) -> usize {
        self.n_actions
    }

    /// (s', P(s' | s, a)) for every s' that (s, a) may lead to.
    pub fn successors(&self, state: usize, action: usize) -> &[(usize, f64)] {
        &self.successors[action * self.n_states + state]
    }

    /// Every (state, action)'s list, action-major: entry a * |S| + s is (s, a)'s.
    pub fn action_major(&self) -> &[Vec<(usize, f64)>] {
        &self.successors
    }

    #[cfg(test)]
    pub fn probability(&self, state: usize, action: usize, next: usize) -> f64 {
        self.successors(state, action)
            .iter()
            .find(|&&(s2, _)| s2 == next)
            .map_or(0.0, |&(_, p)| p)
    }
}

/// P_pi(s, s') = sum_a pi(a|s) P(s'|s, a), each state's row as its few successors.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyTransition {
    rows: Vec<Vec<(usize, f64)>>,
}

impl PolicyTransition {
    /// One step of the state distribution: mass'(s') = sum_s mass(s) P_pi(s, s').
    pub fn advance(&self, mass: &DVector<f64>) -> DVector<f64> {
        let mut next = DVector::zeros(mass.len());
        for (row, &m) in self.rows.iter().zip(mass.iter()) {
            for &(s2, p) in row {
                next[s2] += m * p;
            }
        }
        next
    }

    /// Whether from every state some path of positive probability reaches a state whose row
    /// sums to less than 1 (a terminal one, whose row is empty): exactly when I - P_pi is
    /// invertible, so that the undiscounted Bellman equation has one solution.
    pub fn every_state_can_end(&self) -> bool {
        let mut predecessors = vec![Vec::new(); self.rows.len()];
        for (s, s2, p) in self.entries() {
            if p > 0.0 {
                predecessors[s2].push(s);
            }
        }
        let mut can_end: Vec<bool> = (self.rows.iter())
            .map(|row| row.iter().map(|&(_, p)| p).sum::<f64>() < 1.0 - 1e-9)
            .collect();
        let mut reached: Vec<usize> = (0..can_end.len()).filter(|&s| can_end[s]).collect();
        while let Some(s2) = reached.pop() {
            for &s in &predecessors[s2] {
                if !can_end[s] {
                    can_end[s] = true;
                    reached.push(s);
                }
            }
        }
        can_end.into_iter().all(|c| c)
    }

    /// Every entry P_pi(s, s') that may be nonzero, as (s, s', P_pi(s, s')).
    pub fn entries(&self) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
        let rows = self.rows.iter().enumerate();
        rows.flat_map(|(s, row)| row.iter().map(move |&(s2, p)| (s, s2, p)))
    }
}

impl TabularMdp {
    pub fn n_states(&self) -> usize {
        self.start.len()
    }

    pub fn n_actions(&self) -> usize {
        self.transition.n_actions()
    }

    /// P_pi, with terminal rows empty so values there are 0.
    pub fn policy_transition(&self, policy: &DMatrix<f64>) -> PolicyTransition {
        let rows = (0..self.n_states())
            .map(|s| {
                let mut row: Vec<(usize, f64)> = Vec::new();
                if self.terminal[s] {
                    return row;
                }
                for a in 0..self.n_actions() {
                    for &(s2, p) in self.transition.successors(s, a) {
                        let flow = policy[(s, a)] * p;
                        match row.iter_mut().find(|(next, _)| *next == s2) {
                            Some((_, total)) => *total += flow,
                            None => row.push((s2, flow)),
                        }
                    }
                }
                row
            })
            .collect();
        PolicyTransition { rows }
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
        DMatrix::from_fn(self.n_states(), self.n_actions(), |s, a| {
            if self.terminal[s] {
                return 0.0;
            }
            let expected_next: f64 = self
                .transition
                .successors(s, a)
                .iter()
                .map(|&(s2, p)| p * values[s2])
                .sum();
            self.reward[(s, a)] + gamma * expected_next
        })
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
        let lists = (0..n * n_actions)
            .map(|i| {
                let (s, a) = (i / n_actions, i % n_actions);
                let (states, probabilities): (Vec<usize>, Vec<f64>) =
                    mdp.transition.successors(s, a).iter().copied().unzip();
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
