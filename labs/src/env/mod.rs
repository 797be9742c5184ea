//! Environments: Gymnasium's CartPole-v1, text-map gridworlds, and a vectorized stepper.

pub mod cartpole;
pub mod gridworld;
pub mod maps;
pub mod vec_env;

use crate::Rng;

/// What one environment step reports besides the new observation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    pub reward: f64,
    /// The episode reached a terminal state: nothing follows, so there is no bootstrap.
    pub terminated: bool,
    /// The episode hit its time limit: the state is not terminal, so a value bootstrap is due.
    pub truncated: bool,
}

impl StepOutcome {
    pub fn episode_ended(&self) -> bool {
        self.terminated || self.truncated
    }
}

#[derive(Debug, Clone, thiserror::Error, PartialEq)]
pub enum EnvError {
    #[error("action {action} is out of range: this environment has actions 0..{n_actions}")]
    ActionOutOfRange { action: usize, n_actions: usize },
    #[error("the episode has ended; reset before stepping again")]
    EpisodeEnded,
    #[error("state component {name} is {value}, but must be a finite number")]
    NonFiniteState { name: &'static str, value: f64 },
    #[error("state needs {expected} components, got {got}")]
    StateLength { expected: usize, got: usize },
}

/// A single-agent episodic environment with discrete actions and a flat float32 observation.
pub trait Env: Clone + Send + 'static {
    fn obs_dim(&self) -> usize;
    fn n_actions(&self) -> usize;
    /// Starts a new episode, drawing the start state from the environment's start distribution.
    fn reset(&mut self, rng: &mut Rng);
    fn step(&mut self, action: usize, rng: &mut Rng) -> Result<StepOutcome, EnvError>;
    /// Writes the current observation into `out` (length `obs_dim()`).
    fn write_obs(&self, out: &mut [f32]);

    fn obs(&self) -> Vec<f32> {
        let mut out = vec![0.0; self.obs_dim()];
        self.write_obs(&mut out);
        out
    }
}

pub(crate) fn check_action(action: usize, n_actions: usize) -> Result<(), EnvError> {
    if action < n_actions {
        Ok(())
    } else {
        Err(EnvError::ActionOutOfRange { action, n_actions })
    }
}
