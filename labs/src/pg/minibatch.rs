//! Minibatches drawn from a rollout, and fitting the value function on them.

use super::rollout::Rollout;
use crate::Rng;
use rand::seq::SliceRandom;

#[derive(Debug, Default)]
pub struct Minibatch {
    pub size: usize,
    pub obs: Vec<f32>,
    pub actions: Vec<usize>,
    pub old_log_probs: Vec<f32>,
    /// The behaviour policy's probabilities, as the rollout took them.
    pub old_probs: Vec<f32>,
    pub old_log_prob_taken: Vec<f32>,
    pub old_values: Vec<f32>,
    pub advantages: Vec<f32>,
    pub returns: Vec<f32>,
    /// Scratch: the current policy's log-probabilities and probabilities (their exp, taken
    /// once a sample), and the logits' gradient.
    pub log_probs: Vec<f32>,
    pub probs: Vec<f32>,
    pub d_logits: Vec<f32>,
    /// Scratch: the current value predictions and their gradient.
    pub values: Vec<f32>,
    pub d_values: Vec<f32>,
}

impl Minibatch {
    /// Copies the samples at `indices` out of the rollout; with `normalise`, standardises their
    /// advantages (mean 0, standard deviation 1), as the PPO implementations do per minibatch.
    pub fn gather(&mut self, rollout: &Rollout, indices: &[usize], normalise: bool) {
        let (d, a) = (rollout.obs_dim, rollout.n_actions);
        self.size = indices.len();
        self.obs.clear();
        self.actions.clear();
        self.old_log_probs.clear();
        self.old_probs.clear();
        self.old_log_prob_taken.clear();
        self.old_values.clear();
        self.advantages.clear();
        self.returns.clear();
        for &i in indices {
            self.obs.extend_from_slice(&rollout.obs[i * d..(i + 1) * d]);
            let actions = i * a..(i + 1) * a;
            self.old_log_probs
                .extend_from_slice(&rollout.log_probs()[actions.clone()]);
            self.old_probs.extend_from_slice(&rollout.probs()[actions]);
            self.actions.push(rollout.actions[i]);
            self.old_log_prob_taken.push(rollout.log_prob_taken[i]);
            self.old_values.push(rollout.values[i]);
            self.advantages.push(rollout.advantages[i]);
            self.returns.push(rollout.returns[i]);
        }
        if normalise && self.size > 1 {
            let n = self.size as f32;
            let mean = self.advantages.iter().sum::<f32>() / n;
            let var = self
                .advantages
                .iter()
                .map(|x| (x - mean) * (x - mean))
                .sum::<f32>()
                / (n - 1.0);
            let std = var.sqrt() + 1e-8;
            self.advantages
                .iter_mut()
                .for_each(|x| *x = (*x - mean) / std);
        }
        self.log_probs.resize(self.size * a, 0.0);
        self.d_logits.resize(self.size * a, 0.0);
        self.values.resize(self.size, 0.0);
        self.d_values.resize(self.size, 0.0);
    }
}

/// Shuffled minibatch index lists covering the rollout once (the last one may be smaller).
pub fn shuffled_minibatches(len: usize, minibatch_size: usize, rng: &mut Rng) -> Vec<Vec<usize>> {
    let mut order: Vec<usize> = (0..len).collect();
    order.shuffle(rng);
    order
        .chunks(minibatch_size.max(1))
        .map(<[usize]>::to_vec)
        .collect()
}
