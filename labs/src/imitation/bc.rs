//! Behavioral cloning: supervised learning of the demonstrator's action from its observation.
//! On a gridworld the clone is a table of action counts with a Dirichlet prior; on CartPole an
//! MLP trained by cross-entropy with minibatches and Adam, stopped when a held-out part of
//! the demonstrations stops improving.

use super::trajectory::Trajectory;
use crate::Rng;
use crate::nn::categorical;
use crate::params::{ParamSpec, ParamValues};
use crate::pg::learner::Learner;
use crate::pg::minibatch::shuffled_minibatches;
use nalgebra::DMatrix;
use rand::seq::SliceRandom;
use serde::Serialize;

/// (observation, action) pairs, as many clones and DAgger's aggregate learn from.
#[derive(Debug, Clone, Default)]
pub struct Dataset {
    pub obs: Vec<Vec<f32>>,
    pub acts: Vec<usize>,
}

impl Dataset {
    pub fn from_trajectories(trajectories: &[Trajectory]) -> Self {
        let mut data = Dataset::default();
        for (obs, action) in trajectories.iter().flat_map(Trajectory::pairs) {
            data.push(obs.to_vec(), action);
        }
        data
    }

    pub fn push(&mut self, obs: Vec<f32>, action: usize) {
        self.obs.push(obs);
        self.acts.push(action);
    }

    pub fn len(&self) -> usize {
        self.acts.len()
    }

    pub fn is_empty(&self) -> bool {
        self.acts.is_empty()
    }

    /// The gridworld states (a recorded observation's number) the dataset has a label for, in
    /// order, each once.
    pub fn labelled_states(&self) -> Vec<usize> {
        let mut states: Vec<usize> = self.obs.iter().map(|o| o[0] as usize).collect();
        states.sort_unstable();
        states.dedup();
        states
    }

    /// n(s, a): how often each gridworld state (a recorded observation's number) was shown
    /// with each action.
    pub fn state_action_counts(&self, n_states: usize, n_actions: usize) -> DMatrix<f64> {
        let mut counts = DMatrix::zeros(n_states, n_actions);
        for (obs, &action) in self.obs.iter().zip(&self.acts) {
            counts[(obs[0] as usize, action)] += 1.0;
        }
        counts
    }
}

/// A policy learned from a dataset of the demonstrator's choices.
pub trait Imitator {
    /// Learns from `data` from scratch; one report per epoch.
    fn fit(&mut self, data: &Dataset, rng: &mut Rng) -> Vec<EpochReport>;
    /// pi(. | obs).
    fn probabilities(&mut self, obs: &[f32]) -> Vec<f64>;

    /// pi(. | obs) for many observations at once.
    fn probabilities_of(&mut self, observations: &[&[f32]]) -> Vec<Vec<f64>> {
        observations
            .iter()
            .map(|obs| self.probabilities(obs))
            .collect()
    }

    fn act(&mut self, obs: &[f32], rng: &mut Rng) -> usize {
        let probabilities = self.probabilities(obs);
        let index = rand::distr::weighted::WeightedIndex::new(&probabilities)
            .expect("a policy's probabilities are non-negative and sum to 1");
        rand::distr::Distribution::sample(&index, rng)
    }
}

/// What one epoch of cloning reached on the demonstrations it learned from and on those held
/// out (None when nothing is held out).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EpochReport {
    pub epoch: usize,
    pub train_loss: f64,
    pub train_accuracy: f64,
    pub validation_loss: Option<f64>,
    pub validation_accuracy: Option<f64>,
}

/// Mean cross-entropy and accuracy (the most likely action is the demonstrated one).
pub(super) fn score(clone: &mut dyn Imitator, data: &Dataset, indices: &[usize]) -> (f64, f64) {
    let (mut loss, mut correct) = (0.0, 0.0);
    let observations: Vec<&[f32]> = indices.iter().map(|&i| data.obs[i].as_slice()).collect();
    for (&i, p) in indices.iter().zip(clone.probabilities_of(&observations)) {
        loss -= p[data.acts[i]].max(1e-12).ln();
        let best = (0..p.len()).fold(0, |b, a| if p[a] > p[b] { a } else { b });
        correct += f64::from(u8::from(best == data.acts[i]));
    }
    let n = indices.len().max(1) as f64;
    (loss / n, correct / n)
}

/// The report of a fit made in one pass (a table counted, an optimum solved for): its only
/// epoch, scored on every pair it learned from.
pub(super) fn one_pass(clone: &mut dyn Imitator, data: &Dataset) -> Vec<EpochReport> {
    let all: Vec<usize> = (0..data.len()).collect();
    let (train_loss, train_accuracy) = score(clone, data, &all);
    vec![EpochReport {
        epoch: 1,
        train_loss,
        train_accuracy,
        validation_loss: None,
        validation_accuracy: None,
    }]
}

/// pi(a|s) = (n(s, a) + prior) / (n(s) + |A| prior): the demonstrated frequencies, and the
/// uniform policy in a state nobody demonstrated.
pub struct TabularClone {
    counts: DMatrix<f64>,
    prior: f64,
}

impl TabularClone {
    pub fn new(n_states: usize, n_actions: usize, prior: f64) -> Self {
        TabularClone {
            counts: DMatrix::zeros(n_states, n_actions),
            prior,
        }
    }

    /// The whole policy, |S| x |A|, for exact evaluation on the model.
    pub fn table(&self) -> DMatrix<f64> {
        let n_actions = self.counts.ncols() as f64;
        DMatrix::from_fn(self.counts.nrows(), self.counts.ncols(), |s, a| {
            let total = self.counts.row(s).sum();
            if total + n_actions * self.prior > 0.0 {
                (self.counts[(s, a)] + self.prior) / (total + n_actions * self.prior)
            } else {
                1.0 / n_actions
            }
        })
    }

    /// The table a row per state, as the pages draw it.
    pub fn rows(&self) -> Vec<Vec<f64>> {
        self.table()
            .row_iter()
            .map(|r| r.iter().copied().collect())
            .collect()
    }
}

impl Imitator for TabularClone {
    fn fit(&mut self, data: &Dataset, _rng: &mut Rng) -> Vec<EpochReport> {
        self.counts = data.state_action_counts(self.counts.nrows(), self.counts.ncols());
        one_pass(self, data)
    }

    fn probabilities(&mut self, obs: &[f32]) -> Vec<f64> {
        let state = obs[0] as usize;
        let n_actions = self.counts.ncols() as f64;
        let total = self.counts.row(state).sum() + n_actions * self.prior;
        (0..self.counts.ncols())
            .map(|a| {
                if total > 0.0 {
                    (self.counts[(state, a)] + self.prior) / total
                } else {
                    1.0 / n_actions
                }
            })
            .collect()
    }
}

/// The clone a gridworld lab fits: a table that knows only the states it was shown, or a
/// softmax linear in each state's row that carries what it learned to states it was not.
pub enum GridClone {
    Tabular(TabularClone),
    Softmax(super::softmax_clone::SoftmaxClone),
}

impl GridClone {
    /// The clone `params` ask for on `layout`: the softmax one unless `tabular_clone` is set.
    pub fn for_layout(layout: &crate::env::gridworld::GridLayout, params: &ParamValues) -> Self {
        if params.flag("tabular_clone") {
            GridClone::Tabular(TabularClone::new(layout.n_states(), 4, params.get("prior")))
        } else {
            let features = super::softmax_clone::row_features(layout);
            GridClone::Softmax(super::softmax_clone::SoftmaxClone::new(
                features,
                4,
                params.get("l2"),
            ))
        }
    }

    pub fn table(&self) -> DMatrix<f64> {
        match self {
            GridClone::Tabular(clone) => clone.table(),
            GridClone::Softmax(clone) => clone.table(),
        }
    }

    pub fn rows(&self) -> Vec<Vec<f64>> {
        match self {
            GridClone::Tabular(clone) => clone.rows(),
            GridClone::Softmax(clone) => clone.rows(),
        }
    }
}

impl Imitator for GridClone {
    fn fit(&mut self, data: &Dataset, rng: &mut Rng) -> Vec<EpochReport> {
        match self {
            GridClone::Tabular(clone) => clone.fit(data, rng),
            GridClone::Softmax(clone) => clone.fit(data, rng),
        }
    }

    fn probabilities(&mut self, obs: &[f32]) -> Vec<f64> {
        match self {
            GridClone::Tabular(clone) => clone.probabilities(obs),
            GridClone::Softmax(clone) => clone.probabilities(obs),
        }
    }
}

/// A gridworld clone's parameters and its scripted expert's, shared by the labs that clone on a
/// gridworld, the command line and validation.
pub fn grid_clone_schema() -> Vec<ParamSpec> {
    vec![
        ParamSpec::float(
            "expert_noise",
            0.0,
            0.0,
            1.0,
            "chance that the scripted expert acts at random",
        ),
        ParamSpec::float(
            "prior",
            0.01,
            0.0,
            10.0,
            "pseudo-count of every action in the clone's table",
        ),
        ParamSpec::float("gamma", 0.98, 0.0, 0.999, "the expert's discount factor"),
        ParamSpec::flag(
            "tabular_clone",
            false,
            "clone with a table of counts instead of a softmax linear in the row",
        ),
        ParamSpec::float(
            "l2",
            0.002,
            1e-6,
            10.0,
            "the softmax clone's L2 penalty: larger, less sure of the demonstrated actions",
        ),
    ]
}

/// The MLP clone's parameters, shared by the command line, the page and validation.
pub fn mlp_schema() -> Vec<ParamSpec> {
    vec![
        ParamSpec::integer(
            "epochs",
            50.0,
            1.0,
            1000.0,
            "the most passes over the demonstrations",
        ),
        ParamSpec::integer(
            "minibatch_size",
            64.0,
            1.0,
            65_536.0,
            "samples per gradient step",
        ),
        ParamSpec::float("learning_rate", 1e-3, 0.0, 1.0, "Adam learning rate"),
        ParamSpec::float("adam_eps", 1e-8, 1e-10, 1e-2, "Adam epsilon"),
        ParamSpec::integer(
            "hidden_layers",
            2.0,
            0.0,
            4.0,
            "hidden layers of the policy MLP",
        ),
        ParamSpec::integer("hidden_size", 64.0, 1.0, 1024.0, "units per hidden layer"),
        ParamSpec::flag("relu", false, "ReLU instead of tanh activations"),
        ParamSpec::float(
            "validation_fraction",
            0.2,
            0.0,
            0.9,
            "share of the demonstrations held out to judge the clone",
        ),
        ParamSpec::integer(
            "patience",
            5.0,
            1.0,
            1000.0,
            "epochs without a better held-out loss before stopping",
        ),
    ]
}

/// An MLP policy trained by cross-entropy on the pg engine's learner.
pub struct MlpClone {
    learner: Learner,
    params: ParamValues,
    obs_dim: usize,
}

impl MlpClone {
    pub fn new(obs_dim: usize, n_actions: usize, params: ParamValues, rng: &mut Rng) -> Self {
        MlpClone {
            learner: Learner::new(obs_dim, n_actions, &params, rng),
            params,
            obs_dim,
        }
    }

    /// One pass of minibatch steps over `train`: the mean of -log pi(a_i | s_i).
    fn epoch(&mut self, data: &Dataset, train: &[usize], rng: &mut Rng) {
        let n_actions = self.learner.n_actions;
        let (mut obs, mut log_probs, mut probs, mut d_logits) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for batch in shuffled_minibatches(train.len(), self.params.usize("minibatch_size"), rng) {
            let m = batch.len();
            obs.clear();
            for &i in &batch {
                obs.extend_from_slice(&data.obs[train[i]]);
            }
            log_probs.resize(m * n_actions, 0.0);
            d_logits.clear();
            d_logits.resize(m * n_actions, 0.0);
            self.learner.log_probs(&obs, m, &mut log_probs);
            categorical::probabilities_into(&log_probs, &mut probs);
            for (k, &i) in batch.iter().enumerate() {
                let range = k * n_actions..(k + 1) * n_actions;
                let action = data.acts[train[i]];
                // d(-log pi(a))/dz = pi - onehot(a), averaged over the minibatch.
                categorical::accumulate_grad(
                    &log_probs[range.clone()],
                    &probs[range.clone()],
                    action,
                    -1.0 / m as f32,
                    0.0,
                    &mut d_logits[range],
                );
            }
            // A confident clone gives the other action a probability near f32's subnormal range
            // (a logit gap near 87), and backpropagation through the weights and tanh takes it
            // below: subnormal numbers make every product they enter many times slower
            // (measured: 4.4 s against 0.7 s for one fit). Next to terms of order 1/m they
            // change nothing.
            for d in d_logits.iter_mut().filter(|d| d.abs() < 1e-20) {
                *d = 0.0;
            }
            let learner = &mut self.learner;
            learner.policy_grad.fill(0.0);
            learner
                .policy
                .backward(&mut learner.tape, &d_logits, &mut learner.policy_grad);
            learner.apply_gradients(self.params.get("learning_rate"), 0.0, true, false);
        }
    }
}

/// An MLP fit under way: which samples train and which are held out, and the best epoch so
/// far. `MlpClone::next_epoch` advances it, so a run can show every epoch as it happens.
pub struct Fitting {
    train: Vec<usize>,
    validation: Vec<usize>,
    best: (f64, Vec<f32>, usize),
    epoch: usize,
    pub stopped: bool,
}

impl MlpClone {
    /// Holds out `validation_fraction` of a dataset of `samples` samples, at random.
    pub fn begin(&self, samples: usize, rng: &mut Rng) -> Fitting {
        let mut order: Vec<usize> = (0..samples).collect();
        order.shuffle(rng);
        let held_out = (samples as f64 * self.params.get("validation_fraction")) as usize;
        let train = order.split_off(held_out);
        Fitting {
            train,
            validation: order,
            best: (f64::INFINITY, self.learner.policy.params.clone(), 0),
            epoch: 0,
            stopped: false,
        }
    }

    /// One epoch. The fit stops after `epochs`, or once `patience` epochs pass without a better
    /// held-out loss; then the clone keeps the parameters of its best epoch.
    pub fn next_epoch(
        &mut self,
        fitting: &mut Fitting,
        data: &Dataset,
        rng: &mut Rng,
    ) -> EpochReport {
        fitting.epoch += 1;
        self.epoch(data, &fitting.train, rng);
        let (train_loss, train_accuracy) = score(self, data, &fitting.train);
        let held = (!fitting.validation.is_empty()).then(|| score(self, data, &fitting.validation));
        let judged = held.map_or(train_loss, |h| h.0);
        if judged < fitting.best.0 {
            fitting.best = (judged, self.learner.policy.params.clone(), fitting.epoch);
        }
        fitting.stopped = fitting.epoch >= self.params.usize("epochs")
            || fitting.epoch - fitting.best.2 >= self.params.usize("patience");
        if fitting.stopped {
            self.learner.policy.params.clone_from(&fitting.best.1);
        }
        EpochReport {
            epoch: fitting.epoch,
            train_loss,
            train_accuracy,
            validation_loss: held.map(|h| h.0),
            validation_accuracy: held.map(|h| h.1),
        }
    }
}

impl Imitator for MlpClone {
    fn fit(&mut self, data: &Dataset, rng: &mut Rng) -> Vec<EpochReport> {
        let mut fitting = self.begin(data.len(), rng);
        let mut reports = Vec::new();
        while !fitting.stopped {
            reports.push(self.next_epoch(&mut fitting, data, rng));
        }
        reports
    }

    fn probabilities(&mut self, obs: &[f32]) -> Vec<f64> {
        self.probabilities_of(&[obs])
            .pop()
            .expect("one observation")
    }

    /// One forward pass per chunk of observations, not one per observation.
    fn probabilities_of(&mut self, observations: &[&[f32]]) -> Vec<Vec<f64>> {
        let n_actions = self.learner.n_actions;
        let mut probabilities = Vec::with_capacity(observations.len());
        let (mut batch, mut log_probs) = (Vec::new(), Vec::new());
        for chunk in observations.chunks(1024) {
            batch.clear();
            for obs in chunk {
                debug_assert_eq!(obs.len(), self.obs_dim);
                batch.extend_from_slice(obs);
            }
            log_probs.resize(chunk.len() * n_actions, 0.0);
            self.learner.log_probs(&batch, chunk.len(), &mut log_probs);
            probabilities.extend(
                log_probs
                    .chunks(n_actions)
                    .map(|row| row.iter().map(|&lp| f64::from(lp).exp()).collect()),
            );
        }
        probabilities
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::Env;
    use crate::env::cartpole::CartPole;
    use crate::imitation::experts::demonstrate_cartpole;

    #[test]
    fn the_tabular_clone_is_the_demonstrated_frequencies_and_uniform_elsewhere() {
        let mut data = Dataset::default();
        for action in [1, 1, 1, 2] {
            data.push(vec![0.0], action);
        }
        let mut clone = TabularClone::new(3, 4, 0.5);
        clone.fit(&data, &mut crate::seeded_rng(0));
        let p = clone.probabilities(&[0.0]);
        assert!((p[1] - 3.5 / 6.0).abs() < 1e-12 && (p[0] - 0.5 / 6.0).abs() < 1e-12);
        assert_eq!(clone.probabilities(&[2.0]), vec![0.25; 4]);
    }

    #[test]
    fn an_mlp_clone_of_the_cartpole_controller_balances_the_pole() {
        let mut rng = crate::seeded_rng(1);
        let demos = demonstrate_cartpole(10, &mut rng);
        let data = Dataset::from_trajectories(&demos);
        let params = ParamValues::defaults(mlp_schema());
        let mut clone = MlpClone::new(4, 2, params, &mut rng);
        let reports = clone.fit(&data, &mut rng);
        let last = reports.last().unwrap();
        assert!(last.validation_accuracy.unwrap() > 0.95, "{reports:?}");
        assert!(reports.first().unwrap().train_loss > last.train_loss);
        // Acting greedily, the clone keeps the pole up where the controller would.
        let mut env = CartPole::default();
        env.reset(&mut rng);
        let mut steps = 0;
        while steps < 500 {
            let p = clone.probabilities(&env.obs());
            let action = usize::from(p[1] > p[0]);
            if env.step(action, &mut rng).unwrap().episode_ended() {
                break;
            }
            steps += 1;
        }
        assert!(steps >= 400, "the clone fell after {steps} steps");
    }
}
