//! A demonstration in the shape of the `imitation` library's `TrajectoryWithRew`: `obs` has one
//! more entry than `acts` (the state the last action led to), `rews` one per action, and
//! `terminal` says whether the episode ended in a terminal state rather than at a cut.
//!
//! Observations are what a demonstrator acts on: CartPole's four state components, and on a
//! gridworld the state's index as one number (the cells without walls, row by row).

use crate::env::Env;
use crate::env::cartpole::CartPole;
use crate::env::gridworld::Gridworld;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    pub obs: Vec<Vec<f32>>,
    pub acts: Vec<usize>,
    pub rews: Vec<f64>,
    pub terminal: bool,
}

impl Trajectory {
    pub fn len(&self) -> usize {
        self.acts.len()
    }

    pub fn is_empty(&self) -> bool {
        self.acts.is_empty()
    }

    pub fn episode_return(&self) -> f64 {
        self.rews.iter().sum()
    }

    /// The (observation, action) pairs a clone learns from.
    pub fn pairs(&self) -> impl Iterator<Item = (&[f32], usize)> {
        self.obs
            .iter()
            .map(Vec::as_slice)
            .zip(self.acts.iter().copied())
    }
}

/// What is wrong with an imported trajectory: the field and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {reason}")]
pub struct TrajectoryError {
    pub field: String,
    pub reason: String,
}

fn reject(field: impl Into<String>, reason: impl Into<String>) -> TrajectoryError {
    TrajectoryError {
        field: field.into(),
        reason: reason.into(),
    }
}

/// How an environment's demonstrations look: its observation as recorded, and what a valid
/// one is.
pub trait Demonstrated: Env {
    /// The observation a demonstration records for the current state.
    fn recorded_obs(&self) -> Vec<f32>;
    /// The number of components of a recorded observation.
    fn recorded_size(&self) -> usize;
    /// Why a recorded observation cannot come from this environment, if it cannot.
    fn check_recorded(&self, obs: &[f32]) -> Result<(), String>;
    /// The observation a policy of this environment sees where `recorded` was recorded.
    fn observation_of(&self, recorded: &[f32]) -> Vec<f32>;
}

impl Demonstrated for CartPole {
    fn recorded_obs(&self) -> Vec<f32> {
        self.obs()
    }

    fn recorded_size(&self) -> usize {
        4
    }

    fn check_recorded(&self, _obs: &[f32]) -> Result<(), String> {
        Ok(())
    }

    fn observation_of(&self, recorded: &[f32]) -> Vec<f32> {
        recorded.to_vec()
    }
}

impl Demonstrated for Gridworld {
    fn recorded_obs(&self) -> Vec<f32> {
        vec![self.state() as f32]
    }

    fn recorded_size(&self) -> usize {
        1
    }

    fn check_recorded(&self, obs: &[f32]) -> Result<(), String> {
        let n = self.layout().n_states();
        let state = obs[0];
        if state.fract() != 0.0 || state < 0.0 || state as usize >= n {
            return Err(format!(
                "{state} is not a state of this map (whole numbers 0 to {})",
                n - 1
            ));
        }
        Ok(())
    }

    /// A recorded state's features, as the gridworld's observation lays them out.
    fn observation_of(&self, recorded: &[f32]) -> Vec<f32> {
        let mut obs = vec![0.0; self.obs_dim()];
        self.observe_state(recorded[0] as usize, &mut obs);
        obs
    }
}

/// Checks an imported trajectory against the environment it claims to come from: lengths,
/// observation sizes and values, the action range, finite numbers.
pub fn validate<E: Demonstrated>(trajectory: &Trajectory, env: &E) -> Result<(), TrajectoryError> {
    let steps = trajectory.acts.len();
    if steps == 0 {
        return Err(reject("acts", "a demonstration needs at least one action"));
    }
    if trajectory.obs.len() != steps + 1 {
        return Err(reject(
            "obs",
            format!(
                "has {} entries, but {steps} actions need {} (one more, for the last state reached)",
                trajectory.obs.len(),
                steps + 1
            ),
        ));
    }
    if trajectory.rews.len() != steps {
        return Err(reject(
            "rews",
            format!(
                "has {} entries, but there are {steps} actions",
                trajectory.rews.len()
            ),
        ));
    }
    for (t, obs) in trajectory.obs.iter().enumerate() {
        if obs.len() != env.recorded_size() {
            return Err(reject(
                format!("obs[{t}]"),
                format!(
                    "has {} components, but this environment records {}",
                    obs.len(),
                    env.recorded_size()
                ),
            ));
        }
        if let Some(bad) = obs.iter().find(|v| !v.is_finite()) {
            return Err(reject(
                format!("obs[{t}]"),
                format!("{bad} is not a finite number"),
            ));
        }
        env.check_recorded(obs)
            .map_err(|reason| reject(format!("obs[{t}]"), reason))?;
    }
    if let Some((t, &a)) = trajectory
        .acts
        .iter()
        .enumerate()
        .find(|&(_, &a)| a >= env.n_actions())
    {
        return Err(reject(
            format!("acts[{t}]"),
            format!(
                "{a} is out of range: actions are 0 to {}",
                env.n_actions() - 1
            ),
        ));
    }
    if let Some((t, r)) = trajectory
        .rews
        .iter()
        .enumerate()
        .find(|(_, r)| !r.is_finite())
    {
        return Err(reject(
            format!("rews[{t}]"),
            format!("{r} is not a finite number"),
        ));
    }
    Ok(())
}

/// One episode of `act` from a fresh reset, recorded; at most `max_steps` steps.
pub fn record<E: Demonstrated>(
    env: &mut E,
    max_steps: usize,
    rng: &mut crate::Rng,
    mut act: impl FnMut(&E, &mut crate::Rng) -> usize,
) -> Trajectory {
    env.reset(rng);
    let mut trajectory = Trajectory {
        obs: vec![env.recorded_obs()],
        acts: Vec::new(),
        rews: Vec::new(),
        terminal: false,
    };
    while trajectory.acts.len() < max_steps {
        let action = act(env, rng);
        let outcome = env
            .step(action, rng)
            .expect("the demonstrator acts in range");
        trajectory.acts.push(action);
        trajectory.rews.push(outcome.reward);
        trajectory.obs.push(env.recorded_obs());
        if outcome.episode_ended() {
            trajectory.terminal = outcome.terminated;
            break;
        }
    }
    trajectory
}

/// A person demonstrating, one action at a time: the environment they act in and what they
/// have recorded of the episode so far.
pub struct Demonstration<E> {
    env: E,
    trajectory: Trajectory,
    ended: bool,
}

impl<E: Demonstrated> Demonstration<E> {
    /// A fresh episode of `env`.
    pub fn start(mut env: E, rng: &mut crate::Rng) -> Self {
        env.reset(rng);
        let trajectory = Trajectory {
            obs: vec![env.recorded_obs()],
            acts: Vec::new(),
            rews: Vec::new(),
            terminal: false,
        };
        Demonstration {
            env,
            trajectory,
            ended: false,
        }
    }

    pub fn env(&self) -> &E {
        &self.env
    }

    pub fn trajectory(&self) -> &Trajectory {
        &self.trajectory
    }

    pub fn ended(&self) -> bool {
        self.ended
    }

    /// One action: recorded with its reward and the state it led to.
    pub fn act(
        &mut self,
        action: usize,
        rng: &mut crate::Rng,
    ) -> Result<crate::env::StepOutcome, crate::env::EnvError> {
        if self.ended {
            return Err(crate::env::EnvError::EpisodeEnded);
        }
        let outcome = self.env.step(action, rng)?;
        self.trajectory.acts.push(action);
        self.trajectory.rews.push(outcome.reward);
        self.trajectory.obs.push(self.env.recorded_obs());
        self.trajectory.terminal = outcome.terminated;
        self.ended = outcome.episode_ended();
        Ok(outcome)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::{Features, GridMap};

    fn grid() -> Gridworld {
        Gridworld::new(GridMap::parse("S..\n..G").unwrap(), Features::OneHot)
    }

    fn valid() -> Trajectory {
        Trajectory {
            obs: vec![vec![0.0], vec![1.0], vec![2.0], vec![4.0]],
            acts: vec![1, 1, 2],
            rews: vec![0.0, 0.0, 1.0],
            terminal: true,
        }
    }

    #[test]
    fn every_kind_of_bad_import_names_its_field() {
        let env = grid();
        assert_eq!(validate(&valid(), &env), Ok(()));
        type Spoil = fn(&mut Trajectory);
        let cases: Vec<(Spoil, &str)> = vec![
            (|t| drop(t.obs.pop()), "obs"),
            (|t| t.rews.push(0.0), "rews"),
            (|t| t.acts[1] = 4, "acts[1]"),
            (|t| t.obs[2] = vec![2.0, 0.0], "obs[2]"),
            (|t| t.obs[1] = vec![6.0], "obs[1]"),
            (|t| t.obs[1] = vec![0.5], "obs[1]"),
            (|t| t.obs[3] = vec![f32::NAN], "obs[3]"),
            (|t| t.rews[0] = f64::INFINITY, "rews[0]"),
        ];
        for (spoil, field) in cases {
            let mut trajectory = valid();
            spoil(&mut trajectory);
            let error = validate(&trajectory, &env).unwrap_err();
            assert_eq!(error.field, field, "{error}");
        }
    }

    #[test]
    fn a_demonstration_by_hand_records_every_action_and_stops_at_the_end() {
        let mut rng = crate::seeded_rng(0);
        let mut demonstration = Demonstration::start(grid(), &mut rng);
        assert!(
            demonstration.act(4, &mut rng).is_err(),
            "action 4 is out of range"
        );
        for action in [1, 1, 2] {
            demonstration.act(action, &mut rng).unwrap();
        }
        assert!(demonstration.ended() && demonstration.trajectory().terminal);
        // Right, right, then down onto the goal: state 5 of the 2x3 map.
        let walked = Trajectory {
            obs: vec![vec![0.0], vec![1.0], vec![2.0], vec![5.0]],
            ..valid()
        };
        assert_eq!(demonstration.trajectory(), &walked);
        assert!(
            demonstration.act(1, &mut rng).is_err(),
            "the episode is over"
        );
    }

    #[test]
    fn a_recorded_episode_has_one_more_observation_than_actions() {
        let mut env = grid();
        let mut rng = crate::seeded_rng(0);
        let trajectory = record(&mut env, 50, &mut rng, |_, _| 1);
        assert_eq!(trajectory.obs.len(), trajectory.acts.len() + 1);
        assert_eq!(validate(&trajectory, &env), Ok(()));
    }
}
