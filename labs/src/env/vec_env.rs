//! N copies of an environment stepped together, with auto-reset.
//!
//! When an episode ends, the environment is reset at once and the observation buffer holds the
//! first observation of the next episode; the true last observation of the ended episode is kept
//! in `final_obs`, because bootstrapping at a time-limit truncation needs V(s_final), not V(s_0').

use super::{Env, EnvError, StepOutcome};
use crate::{Rng, stream, stream_rng};

/// Statistics of an episode that ended in a vectorized step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinishedEpisode {
    pub env_index: usize,
    pub episode_return: f64,
    pub length: u32,
}

pub struct VecEnv<E: Env> {
    envs: Vec<E>,
    rngs: Vec<Rng>,
    obs_dim: usize,
    /// Current observations, `num_envs * obs_dim`, one environment after another.
    obs: Vec<f32>,
    /// For environments whose episode ended in the last step: that episode's last observation.
    final_obs: Vec<Option<Vec<f32>>>,
    running_return: Vec<f64>,
    running_length: Vec<u32>,
}

impl<E: Env> VecEnv<E> {
    /// `num_envs` copies of `prototype`, each drawing from its own stream of `seed`.
    pub fn new(prototype: E, num_envs: usize, seed: u64) -> Self {
        assert!(
            num_envs > 0,
            "a vectorized environment needs at least one copy"
        );
        let obs_dim = prototype.obs_dim();
        let mut envs = vec![prototype; num_envs];
        let mut rngs: Vec<Rng> = (0..num_envs as u64)
            .map(|i| stream_rng(seed, stream::FIRST_ENVIRONMENT + i))
            .collect();
        let mut obs = vec![0.0; num_envs * obs_dim];
        for ((env, rng), out) in envs.iter_mut().zip(&mut rngs).zip(obs.chunks_mut(obs_dim)) {
            env.reset(rng);
            env.write_obs(out);
        }
        Self {
            envs,
            rngs,
            obs_dim,
            obs,
            final_obs: vec![None; num_envs],
            running_return: vec![0.0; num_envs],
            running_length: vec![0; num_envs],
        }
    }

    pub fn num_envs(&self) -> usize {
        self.envs.len()
    }

    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    pub fn n_actions(&self) -> usize {
        self.envs[0].n_actions()
    }

    pub fn obs(&self) -> &[f32] {
        &self.obs
    }

    pub fn envs(&self) -> &[E] {
        &self.envs
    }

    /// The true last observation of environment `i`'s episode, if it ended in the last step.
    pub fn final_obs(&self, i: usize) -> Option<&[f32]> {
        self.final_obs[i].as_deref()
    }

    /// Steps every environment with its action; outcomes go into `outcomes` (one per env) and
    /// ended episodes are appended to `finished`.
    pub fn step(
        &mut self,
        actions: &[usize],
        outcomes: &mut Vec<StepOutcome>,
        finished: &mut Vec<FinishedEpisode>,
    ) -> Result<(), EnvError> {
        assert_eq!(actions.len(), self.envs.len(), "one action per environment");
        outcomes.clear();
        for (i, &action) in actions.iter().enumerate() {
            let (env, rng) = (&mut self.envs[i], &mut self.rngs[i]);
            let out = &mut self.obs[i * self.obs_dim..(i + 1) * self.obs_dim];
            let outcome = env.step(action, rng)?;
            self.running_return[i] += outcome.reward;
            self.running_length[i] += 1;
            if outcome.episode_ended() {
                let mut last = vec![0.0; self.obs_dim];
                env.write_obs(&mut last);
                self.final_obs[i] = Some(last);
                finished.push(FinishedEpisode {
                    env_index: i,
                    episode_return: self.running_return[i],
                    length: self.running_length[i],
                });
                self.running_return[i] = 0.0;
                self.running_length[i] = 0;
                env.reset(rng);
            } else {
                self.final_obs[i] = None;
            }
            env.write_obs(out);
            outcomes.push(outcome);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::cartpole::{CartPole, MAX_EPISODE_STEPS};
    use crate::seeded_rng;
    use rand::Rng as _;

    #[test]
    fn environments_and_the_trainer_draw_from_different_streams() {
        let draws = |mut rng: Rng| -> Vec<u64> { (0..4).map(|_| rng.random()).collect() };
        for seed in [0, 1, 77] {
            let trainer = draws(stream_rng(seed, stream::TRAINER));
            let first_env = draws(stream_rng(seed, stream::FIRST_ENVIRONMENT));
            let second_env = draws(stream_rng(seed, stream::FIRST_ENVIRONMENT + 1));
            let animation = draws(stream_rng(seed, stream::ANIMATION));
            assert_ne!(trainer, first_env);
            assert_ne!(first_env, second_env);
            assert_ne!(trainer, animation);
            // Another seed's trainer is no environment of this one either.
            assert_ne!(draws(stream_rng(seed + 1, stream::TRAINER)), first_env);
        }
    }

    #[test]
    fn auto_resets_and_keeps_the_true_final_observation() {
        let mut venv = VecEnv::new(CartPole::default(), 3, 11);
        let (mut outcomes, mut finished) = (Vec::new(), Vec::new());
        let mut shadow: Vec<CartPole> = venv.envs().to_vec();
        let mut rng = seeded_rng(0);
        let mut ends = 0;
        for _ in 0..200 {
            // Always push right: every pole falls within a few dozen steps.
            venv.step(&[1, 1, 1], &mut outcomes, &mut finished).unwrap();
            for (i, outcome) in outcomes.iter().enumerate() {
                shadow[i].step(1, &mut rng).unwrap();
                if outcome.episode_ended() {
                    ends += 1;
                    assert!(outcome.terminated && !outcome.truncated);
                    assert_eq!(venv.final_obs(i).unwrap(), shadow[i].obs().as_slice());
                    // The buffer now holds the next episode's first observation.
                    let first = &venv.obs()[i * 4..i * 4 + 4];
                    assert!(first.iter().all(|v| v.abs() < 0.05));
                    shadow[i] = venv.envs()[i].clone();
                } else {
                    assert!(venv.final_obs(i).is_none());
                }
            }
        }
        assert!(ends >= 3);
        assert_eq!(finished.len(), ends);
        assert!(
            finished
                .iter()
                .all(|e| e.episode_return == e.length as f64 && e.length < 100)
        );
    }

    #[test]
    fn reports_truncation_apart_from_termination() {
        // Pushing towards where the pole is heading keeps it up for the whole time limit.
        let mut venv = VecEnv::new(CartPole::default(), 1, 3);
        let (mut outcomes, mut finished) = (Vec::new(), Vec::new());
        let mut steps = 0;
        loop {
            let [_, _, theta, theta_dot] = venv.envs()[0].state();
            venv.step(
                &[usize::from(theta + 0.5 * theta_dot > 0.0)],
                &mut outcomes,
                &mut finished,
            )
            .unwrap();
            steps += 1;
            if outcomes[0].episode_ended() {
                break;
            }
        }
        assert_eq!(steps, MAX_EPISODE_STEPS);
        assert!(outcomes[0].truncated && !outcomes[0].terminated);
        assert_eq!(finished[0].length, MAX_EPISODE_STEPS);
    }

    #[test]
    fn same_seed_same_episodes() {
        let run = |seed| {
            let mut venv = VecEnv::new(CartPole::default(), 2, seed);
            let (mut outcomes, mut finished) = (Vec::new(), Vec::new());
            for t in 0..300 {
                venv.step(&[t % 2, (t / 3) % 2], &mut outcomes, &mut finished)
                    .unwrap();
            }
            (venv.obs().to_vec(), finished)
        };
        assert_eq!(run(5), run(5));
        assert_ne!(run(5).0, run(6).0);
    }
}
