//! Minibatches drawn from a rollout, and fitting the value function on them.

use super::rollout::Rollout;
use crate::Rng;
use crate::nn::exp_ln;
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
    /// Scratch: log r_t and r_t = pi_theta(a_t|s_t) / pi_theta_k(a_t|s_t) of each sample.
    pub log_ratios: Vec<f64>,
    pub ratios: Vec<f64>,
    pub d_logits: Vec<f32>,
    /// Scratch: the current value predictions and their gradient.
    pub values: Vec<f32>,
    pub d_values: Vec<f32>,
}

impl Minibatch {
    /// Copies the samples at `indices` out of the rollout; with `normalise`, standardises their
    /// advantages (mean 0, standard deviation 1), as the PPO implementations do per minibatch.
    pub fn gather(&mut self, rollout: &Rollout, indices: &[usize], normalise: bool) {
        // CartPole's four observations and two actions as constants, so that each sample's
        // copies are a few moves rather than calls to memcpy (the same entries).
        match (rollout.obs_dim, rollout.n_actions) {
            (4, 2) => self.gather_samples(rollout, indices, (4, 2)),
            (d, a) => self.gather_samples(rollout, indices, (d, a)),
        }
        if normalise && self.size > 1 {
            self.normalise_advantages();
        }
        let a = rollout.n_actions;
        self.log_probs.resize(self.size * a, 0.0);
        self.d_logits.resize(self.size * a, 0.0);
        self.values.resize(self.size, 0.0);
        self.d_values.resize(self.size, 0.0);
    }

    #[inline(always)]
    fn gather_samples(&mut self, rollout: &Rollout, indices: &[usize], (d, a): (usize, usize)) {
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
    }

    /// Standardises the advantages (mean 0, standard deviation 1).
    fn normalise_advantages(&mut self) {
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

    /// The ratios r_t of the actions taken, under the policy whose log-probabilities are in
    /// `log_probs` (`n_actions` a sample), and their logarithms, in double precision: the
    /// approximate KL (r - 1) - log r is a difference of nearly equal numbers.
    pub fn take_ratios(&mut self, n_actions: usize) {
        self.log_ratios.clear();
        self.log_ratios.extend((0..self.size).map(|i| {
            f64::from(self.log_probs[i * n_actions + self.actions[i]] - self.old_log_prob_taken[i])
        }));
        self.ratios.clear();
        self.ratios.extend_from_slice(&self.log_ratios);
        exp_ln::exp_in_place_f64(&mut self.ratios);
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
