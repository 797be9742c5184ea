//! Behavioral cloning with function approximation on a gridworld: a softmax policy that is
//! linear in the state's features,
//!
//!   pi(a | s) = exp(phi(s) . w_a) / sum_b exp(phi(s) . w_b),
//!
//! fitted to the demonstrations by cross-entropy with an L2 penalty,
//!
//!   L(w) = -(1/N) sum_i log pi(a_i | s_i) + (lambda / 2) ||w||^2.
//!
//! On a gridworld phi(s) is (1, row): the clone knows which lane of the map it is in, counted
//! from the middle row, and nothing of how far along it is. Unlike the tabular clone it
//! generalises: a state nobody demonstrated, a lane beside the expert's path, gets the path's
//! action, as surely as the path itself. That is Ross et al.'s premise for eps T^2, a clone
//! that, once it has left the expert's states, keeps doing what it did there and stays wrong.
//! The same class can also steer back (an action's logit growing with the distance from the
//! path) once it is shown states off the path, which is what DAgger shows it. (With the column
//! as a feature too, the best linear compromise shifts along the road, and DAgger's own
//! mistakes grow with the distance travelled.)

use super::bc::{Dataset, EpochReport, Imitator, one_pass};
use crate::Rng;
use crate::env::gridworld::GridLayout;
use crate::nn::categorical::log_softmax;
use nalgebra::{DMatrix, DVector};

/// Newton steps at most in one fit; from zero weights about ten reach the optimum.
const MAX_STEPS: usize = 200;

/// The shortest fraction of a Newton step the line search tries.
const SHORTEST_STEP: f64 = 1e-12;

pub struct SoftmaxClone {
    /// phi(s), one row per state.
    features: DMatrix<f64>,
    /// w, one column per action.
    weights: DMatrix<f64>,
    l2: f64,
}

/// (1, row) of every state of `layout`, the row counted from the map's middle row.
pub fn row_features(layout: &GridLayout) -> DMatrix<f64> {
    let middle_row = (layout.map.height as f64 - 1.0) / 2.0;
    DMatrix::from_fn(layout.n_states(), 2, |s, j| {
        if j == 0 {
            1.0
        } else {
            layout.positions[s].0 as f64 - middle_row
        }
    })
}

impl SoftmaxClone {
    pub fn new(features: DMatrix<f64>, n_actions: usize, l2: f64) -> Self {
        let dim = features.ncols();
        SoftmaxClone {
            features,
            weights: DMatrix::zeros(dim, n_actions),
            l2,
        }
    }

    /// The whole policy, |S| x |A|, for exact evaluation on the model.
    pub fn table(&self) -> DMatrix<f64> {
        self.policy_at(&self.features)
    }

    /// pi(. | s) of the states whose features are the rows of `features`, a row each.
    fn policy_at(&self, features: &DMatrix<f64>) -> DMatrix<f64> {
        let logits = features * &self.weights;
        let (n_states, n_actions) = logits.shape();
        // Each state's logits one after another, as the log-softmax reads them.
        let by_state = logits.transpose();
        let mut log_probs = vec![0.0; by_state.len()];
        log_softmax(by_state.as_slice(), n_actions, &mut log_probs);
        DMatrix::from_fn(n_states, n_actions, |s, a| {
            log_probs[s * n_actions + a].exp()
        })
    }

    /// The table a row per state, as the pages draw it.
    pub fn rows(&self) -> Vec<Vec<f64>> {
        self.table()
            .row_iter()
            .map(|r| r.iter().copied().collect())
            .collect()
    }

    /// L(w) on the demonstrations.
    fn loss(&self, demonstrated: &Demonstrated) -> f64 {
        let table = self.policy_at(&demonstrated.features);
        let cross_entropy: f64 = demonstrated
            .counts
            .iter()
            .zip(table.iter())
            .filter(|(n, _)| **n > 0.0)
            .map(|(n, p)| -n * p.max(1e-300).ln())
            .sum();
        cross_entropy / demonstrated.total + 0.5 * self.l2 * self.weights.norm_squared()
    }

    /// The gradient and Hessian of L at the current weights, over w flattened action by
    /// action: (1/N) sum_s [n(s) pi_s - n(s, .)] (x) phi(s) + lambda w, and
    /// (1/N) sum_s n(s) (diag(pi_s) - pi_s pi_s^T) (x) phi(s) phi(s)^T + lambda I.
    fn derivatives(&self, demonstrated: &Demonstrated) -> (DVector<f64>, DMatrix<f64>) {
        let (dim, n_actions) = self.weights.shape();
        let Demonstrated {
            features,
            counts,
            total,
        } = demonstrated;
        let table = self.policy_at(features);
        let mut gradient = DVector::zeros(dim * n_actions);
        let mut hessian = DMatrix::identity(dim * n_actions, dim * n_actions) * self.l2;
        for (s, phi) in features.row_iter().enumerate() {
            let visits = counts.row(s).sum();
            let share = visits / total;
            for a in 0..n_actions {
                let pa = table[(s, a)];
                let residual = (visits * pa - counts[(s, a)]) / total;
                for (i, &phi_i) in phi.iter().enumerate() {
                    gradient[a * dim + i] += residual * phi_i;
                }
                for b in 0..n_actions {
                    let curvature = if a == b {
                        pa - pa * pa
                    } else {
                        -pa * table[(s, b)]
                    };
                    for (i, &phi_i) in phi.iter().enumerate() {
                        for (j, &phi_j) in phi.iter().enumerate() {
                            hessian[(a * dim + i, b * dim + j)] +=
                                phi_i * phi_j * share * curvature;
                        }
                    }
                }
            }
        }
        gradient += DVector::from_column_slice(self.weights.as_slice()) * self.l2;
        (gradient, hessian)
    }

    /// Newton's method on L from zero weights, each step halved until L falls; returns the
    /// steps it took.
    fn minimise(&mut self, demonstrated: &Demonstrated) -> usize {
        self.weights.fill(0.0);
        let mut loss = self.loss(demonstrated);
        for steps in 0..MAX_STEPS {
            let (gradient, hessian) = self.derivatives(demonstrated);
            let Some(cholesky) = hessian.cholesky() else {
                return steps;
            };
            let direction = cholesky.solve(&gradient);
            // The Newton decrement (Boyd and Vandenberghe, 9.5.1): what the whole step lowers L
            // by, to second order. Once that is below L's own rounding no step can be seen to
            // lower it: the minimum to float64 precision. (A bound on the gradient instead was
            // never met by some fits, whose gradient stalls at its own rounding, a few 1e-10,
            // and which then took 200 steps of 30 halvings each.)
            if gradient.dot(&direction) / 2.0 <= f64::EPSILON * loss {
                return steps;
            }
            let step = DMatrix::from_column_slice(
                self.weights.nrows(),
                self.weights.ncols(),
                direction.as_slice(),
            );
            match self.line_search(&step, loss, demonstrated) {
                Some(lowered) => loss = lowered,
                None => return steps,
            }
        }
        MAX_STEPS
    }

    /// Moves the weights by `-length step`, `length` halved from 1 until L falls below `loss`,
    /// and returns the lowered L; or, where no length down to `SHORTEST_STEP` lowers it, leaves
    /// the weights as they were and returns None.
    fn line_search(
        &mut self,
        step: &DMatrix<f64>,
        loss: f64,
        demonstrated: &Demonstrated,
    ) -> Option<f64> {
        let start = self.weights.clone();
        let mut length = 1.0;
        while length >= SHORTEST_STEP {
            self.weights = &start - step * length;
            let moved = self.loss(demonstrated);
            if moved < loss {
                return Some(moved);
            }
            length /= 2.0;
        }
        self.weights = start;
        None
    }
}

/// The demonstrations as the fit reads them: only the states they visit (L and its derivatives
/// take nothing from the others), in order, with their features and counts n(s, a), out of
/// `total` pairs.
struct Demonstrated {
    features: DMatrix<f64>,
    counts: DMatrix<f64>,
    total: f64,
}

impl Demonstrated {
    fn new(data: &Dataset, features: &DMatrix<f64>, n_actions: usize) -> Self {
        let counts = data.state_action_counts(features.nrows(), n_actions);
        let visited: Vec<usize> = (0..counts.nrows())
            .filter(|&s| counts.row(s).sum() > 0.0)
            .collect();
        Demonstrated {
            features: features.select_rows(&visited),
            counts: counts.select_rows(&visited),
            total: data.len().max(1) as f64,
        }
    }
}

/// pi(. | s) from its logits, by the policy heads' own log-softmax.
fn softmax(logits: &[f64]) -> Vec<f64> {
    let mut log_probs = vec![0.0; logits.len()];
    log_softmax(logits, logits.len(), &mut log_probs);
    log_probs.into_iter().map(f64::exp).collect()
}

impl Imitator for SoftmaxClone {
    /// L is strictly convex, so Newton's method reaches its one minimum, and the same data give
    /// the same clone.
    fn fit(&mut self, data: &Dataset, _rng: &mut Rng) -> Vec<EpochReport> {
        let demonstrated = Demonstrated::new(data, &self.features, self.weights.ncols());
        self.minimise(&demonstrated);
        one_pass(self, data)
    }

    fn probabilities(&mut self, obs: &[f32]) -> Vec<f64> {
        let logits = self.features.row(obs[0] as usize) * &self.weights;
        softmax(logits.as_slice())
    }

    /// The table's rows, computed once for all the observations (a state's row is what
    /// `probabilities` gives it, bit for bit).
    fn probabilities_of(&mut self, observations: &[&[f32]]) -> Vec<Vec<f64>> {
        let table = self.table();
        observations
            .iter()
            .map(|obs| table.row(obs[0] as usize).iter().copied().collect())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::imitation::bc::score;

    fn dataset(pairs: &[(usize, usize)]) -> Dataset {
        let mut data = Dataset::default();
        for &(state, action) in pairs {
            data.push(vec![state as f32], action);
        }
        data
    }

    /// With one-hot features and almost no penalty the clone is a table of the demonstrated
    /// frequencies.
    #[test]
    fn with_one_hot_features_and_a_tiny_penalty_it_fits_the_frequencies() {
        let mut clone = SoftmaxClone::new(DMatrix::identity(2, 2), 3, 1e-7);
        let data = dataset(&[(0, 0), (0, 0), (0, 0), (0, 1), (1, 2), (1, 1)]);
        clone.fit(&data, &mut crate::seeded_rng(0));
        let table = clone.table();
        for (s, expected) in [[0.75, 0.25, 0.0], [0.0, 0.5, 0.5]].iter().enumerate() {
            for (a, p) in expected.iter().enumerate() {
                assert!(
                    (table[(s, a)] - p).abs() < 1e-3,
                    "pi({a}|{s}) = {}",
                    table[(s, a)]
                );
            }
        }
    }

    /// The fit is the penalised optimum: its gradient is zero and any nudge raises the loss.
    #[test]
    fn the_fit_is_the_minimum_of_the_penalised_cross_entropy() {
        let features = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 1.0, 1.0, 1.0]);
        let mut clone = SoftmaxClone::new(features, 2, 0.1);
        let data = dataset(&[(0, 0), (1, 1), (2, 0), (2, 1), (2, 1)]);
        clone.fit(&data, &mut crate::seeded_rng(0));
        let loss = |clone: &mut SoftmaxClone| {
            let all: Vec<usize> = (0..data.len()).collect();
            score(clone, &data, &all).0 + 0.05 * clone.weights.norm_squared()
        };
        let best = loss(&mut clone);
        for i in 0..clone.weights.len() {
            for nudge in [-1e-3, 1e-3] {
                clone.weights[i] += nudge;
                assert!(loss(&mut clone) > best, "weight {i} nudged by {nudge}");
                clone.weights[i] -= nudge;
            }
        }
    }

    /// Pairs in which no row explains the action (two of them at random, anywhere on a 20 x 20
    /// map): the fitted clone's gradient stalls at its own rounding, above 1e-10 (the bound the
    /// fit once waited for, through 200 steps of 30 halvings each). It stops at the minimum in
    /// at most 15 Newton steps; about ten is what a fit from zero weights takes.
    #[test]
    fn a_fit_whose_gradient_stalls_at_its_rounding_stops_in_a_few_newton_steps() {
        use rand::Rng as _;
        let open = format!("S{}\n", ".".repeat(19)) + &format!("{}\n", ".".repeat(20)).repeat(18);
        let layout = GridLayout::new(
            crate::env::gridworld::GridMap::parse(&(open + &".".repeat(19) + "G\n")).unwrap(),
        );
        let mut rng = crate::seeded_rng(0);
        let mut data = Dataset::default();
        for _ in 0..64 {
            let state = rng.random_range(0..layout.n_states());
            data.push(vec![state as f32], rng.random_range(1..3));
        }
        let features = row_features(&layout);
        let demonstrated = Demonstrated::new(&data, &features, 4);
        let mut clone = SoftmaxClone::new(features, 4, 0.002);
        let steps = clone.minimise(&demonstrated);
        let (gradient, _) = clone.derivatives(&demonstrated);
        assert!(steps <= 15, "{steps} Newton steps");
        assert!(gradient.amax() > 1e-10, "these pairs no longer stall");
        assert!(gradient.amax() < 1e-8, "gradient {:e}", gradient.amax());
    }

    /// A score reads the whole table once for its batch; each state's row is what the clone
    /// gives that state alone.
    #[test]
    fn a_batch_of_observations_gets_each_states_own_probabilities() {
        let layout = GridLayout::new(
            crate::env::gridworld::GridMap::parse(".....\nG...S\n.....\n").unwrap(),
        );
        let mut clone = SoftmaxClone::new(row_features(&layout), 4, 0.01);
        let pairs: Vec<(usize, usize)> = (0..layout.n_states()).map(|s| (s, s % 3)).collect();
        clone.fit(&dataset(&pairs), &mut crate::seeded_rng(0));
        let observations: Vec<[f32; 1]> = (0..layout.n_states()).map(|s| [s as f32]).collect();
        let batch: Vec<&[f32]> = observations.iter().map(|obs| obs.as_slice()).collect();
        for (obs, row) in observations.iter().zip(clone.probabilities_of(&batch)) {
            assert_eq!(row, clone.probabilities(obs), "state {}", obs[0]);
        }
    }

    /// The point of the clone: a state beside the demonstrated path, that nobody demonstrated,
    /// takes the path's action as surely as the path does.
    #[test]
    fn a_state_beside_the_path_takes_the_paths_action_as_surely() {
        let layout = GridLayout::new(
            crate::env::gridworld::GridMap::parse(".....\nG...S\n.....\n").unwrap(),
        );
        let mut clone = SoftmaxClone::new(row_features(&layout), 4, 0.01);
        let west = 3;
        let mut data = Dataset::default();
        for column in 1..5 {
            data.push(vec![layout.state_at(1, column).unwrap() as f32], west);
        }
        clone.fit(&data, &mut crate::seeded_rng(0));
        let on_path = clone.probabilities(&[layout.state_at(1, 3).unwrap() as f32]);
        let beside = clone.probabilities(&[layout.state_at(0, 3).unwrap() as f32]);
        assert!(on_path[west] > 0.9, "{on_path:?}");
        assert!(
            (beside[west] - on_path[west]).abs() < 1e-6,
            "{beside:?} {on_path:?}"
        );
    }
}
