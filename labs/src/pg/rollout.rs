//! Collecting a rollout: num_steps steps of every environment under the current policy, with
//! what the update needs (log-probabilities, values, bootstrap values), then GAE over it.
//! Arrays are laid out `[step][env]`.

use super::gae::gae_in_place;
use super::learner::Learner;
use crate::env::vec_env::{FinishedEpisode, VecEnv};
use crate::env::{Env, EnvError, StepOutcome};
use crate::nn::categorical;

#[derive(Debug, Default)]
pub struct Rollout {
    pub obs_dim: usize,
    pub n_actions: usize,
    pub obs: Vec<f32>,
    pub actions: Vec<usize>,
    /// Every action's log-probability under the behaviour policy, `n_actions` per sample, and
    /// their exp (taken once a rollout, not in every minibatch of every epoch): private, so
    /// that the two are only set together.
    log_probs: Vec<f32>,
    probs: Vec<f32>,
    /// log pi_old(a_t | s_t) of the action taken.
    pub log_prob_taken: Vec<f32>,
    pub values: Vec<f32>,
    pub rewards: Vec<f32>,
    /// V(s_{t+1}) as the TD residual sees it: 0 after termination, V(final obs) after truncation.
    pub next_values: Vec<f32>,
    pub episode_ended: Vec<bool>,
    pub advantages: Vec<f32>,
    pub returns: Vec<f32>,
    outcomes: Vec<StepOutcome>,
    step_actions: Vec<usize>,
}

impl Rollout {
    pub fn len(&self) -> usize {
        self.actions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.actions.is_empty()
    }

    /// log pi_old(. | s_t): every action's log-probability under the behaviour policy.
    pub fn log_probs(&self) -> &[f32] {
        &self.log_probs
    }

    /// pi_old(. | s_t), the exp of `log_probs`.
    pub fn probs(&self) -> &[f32] {
        &self.probs
    }

    /// Replaces the behaviour policy's log-probabilities (and so its probabilities).
    pub fn set_log_probs(&mut self, log_probs: &[f32]) {
        self.log_probs.clear();
        self.log_probs.extend_from_slice(log_probs);
        categorical::probabilities_into(&self.log_probs, &mut self.probs);
    }

    /// Runs the policy for `num_steps` in every environment, sampling actions.
    pub fn collect<E: Env>(
        &mut self,
        venv: &mut VecEnv<E>,
        learner: &mut Learner,
        num_steps: usize,
        rng: &mut crate::Rng,
        finished: &mut Vec<FinishedEpisode>,
    ) -> Result<(), EnvError> {
        let (n, obs_dim, n_actions) = (venv.num_envs(), venv.obs_dim(), venv.n_actions());
        self.obs_dim = obs_dim;
        self.n_actions = n_actions;
        self.obs.clear();
        self.actions.clear();
        self.log_probs.clear();
        self.log_prob_taken.clear();
        self.values.clear();
        self.rewards.clear();
        self.next_values.clear();
        self.episode_ended.clear();
        for _ in 0..num_steps {
            self.obs.extend_from_slice(venv.obs());
            let start = self.log_probs.len();
            self.log_probs.resize(start + n * n_actions, 0.0);
            learner.log_probs(venv.obs(), n, &mut self.log_probs[start..]);
            self.step_actions.clear();
            for column in self.log_probs[start..].chunks(n_actions) {
                let action = categorical::sample(column, rng);
                self.step_actions.push(action);
                self.log_prob_taken.push(column[action]);
            }
            let value_start = self.values.len();
            self.values.resize(value_start + n, 0.0);
            learner.values(venv.obs(), n, &mut self.values[value_start..]);
            venv.step(&self.step_actions, &mut self.outcomes, finished)?;
            self.actions.extend_from_slice(&self.step_actions);
            for (e, outcome) in self.outcomes.iter().enumerate() {
                self.rewards.push(outcome.reward as f32);
                self.episode_ended.push(outcome.episode_ended());
                // After a truncation the bootstrap is V(true final observation); episodes that go
                // on get theirs below, once the next step's values are known.
                self.next_values.push(if outcome.truncated {
                    learner.value_of(
                        venv.final_obs(e)
                            .expect("an ended episode keeps its final observation"),
                    )
                } else {
                    0.0
                });
            }
        }
        categorical::probabilities_into(&self.log_probs, &mut self.probs);
        let mut last_values = vec![0.0; n];
        learner.values(venv.obs(), n, &mut last_values);
        for t in 0..num_steps {
            for (e, &last_value) in last_values.iter().enumerate() {
                let i = t * n + e;
                if !self.episode_ended[i] {
                    self.next_values[i] = if t + 1 < num_steps {
                        self.values[i + n]
                    } else {
                        last_value
                    };
                }
            }
        }
        Ok(())
    }

    pub fn compute_advantages(&mut self, num_envs: usize, gamma: f32, lambda: f32) {
        let len = self.len();
        self.advantages.resize(len, 0.0);
        self.returns.resize(len, 0.0);
        gae_in_place(
            num_envs,
            &self.rewards,
            &self.values,
            &self.next_values,
            &self.episode_ended,
            gamma,
            lambda,
            &mut self.advantages,
            &mut self.returns,
        );
    }

    /// 1 - Var(R - V) / Var(R): how much of the return's variance the value function explains.
    pub fn explained_variance(&self) -> f64 {
        let var_returns = variance(self.returns.iter().map(|&r| f64::from(r)));
        let residual = variance(
            self.returns
                .iter()
                .zip(&self.values)
                .map(|(&r, &v)| f64::from(r - v)),
        );
        if var_returns == 0.0 {
            f64::NAN
        } else {
            1.0 - residual / var_returns
        }
    }
}

fn variance(values: impl Iterator<Item = f64> + Clone) -> f64 {
    let n = values.clone().count() as f64;
    let mean = values.clone().sum::<f64>() / n;
    values.map(|v| (v - mean).powi(2)).sum::<f64>() / n
}
