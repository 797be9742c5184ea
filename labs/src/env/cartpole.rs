//! Gymnasium's `CartPole-v1`, bit for bit: float64 state, explicit Euler integration, the same
//! constants, strict termination thresholds, reward 1 on every step (the last one included),
//! truncation after 500 steps, and float32 observations.

use super::{Env, EnvError, StepOutcome, check_action};
use crate::Rng;
use rand::Rng as _;

pub const GRAVITY: f64 = 9.8;
pub const MASS_CART: f64 = 1.0;
pub const MASS_POLE: f64 = 0.1;
pub const TOTAL_MASS: f64 = MASS_POLE + MASS_CART;
/// Half the pole's length, as in Gymnasium.
pub const HALF_LENGTH: f64 = 0.5;
pub const POLE_MASS_LENGTH: f64 = MASS_POLE * HALF_LENGTH;
pub const FORCE_MAG: f64 = 10.0;
pub const TAU: f64 = 0.02;
pub const THETA_THRESHOLD: f64 = 12.0 * 2.0 * std::f64::consts::PI / 360.0;
pub const X_THRESHOLD: f64 = 2.4;
pub const MAX_EPISODE_STEPS: u32 = 500;
pub const STATE_NAMES: [&str; 4] = ["x", "x_dot", "theta", "theta_dot"];

#[derive(Debug, Clone, PartialEq)]
pub struct CartPole {
    /// `[x, x_dot, theta, theta_dot]`, kept in float64 as Gymnasium does.
    state: [f64; 4],
    elapsed_steps: u32,
    ended: bool,
}

impl Default for CartPole {
    fn default() -> Self {
        Self {
            state: [0.0; 4],
            elapsed_steps: 0,
            ended: false,
        }
    }
}

impl CartPole {
    /// An episode that starts from a given internal state (for hand-checked rollouts).
    pub fn from_state(state: &[f64]) -> Result<Self, EnvError> {
        if state.len() != 4 {
            return Err(EnvError::StateLength {
                expected: 4,
                got: state.len(),
            });
        }
        for (&value, name) in state.iter().zip(STATE_NAMES) {
            if !value.is_finite() {
                return Err(EnvError::NonFiniteState { name, value });
            }
        }
        Ok(Self {
            state: [state[0], state[1], state[2], state[3]],
            elapsed_steps: 0,
            ended: false,
        })
    }

    pub fn state(&self) -> [f64; 4] {
        self.state
    }

    pub fn elapsed_steps(&self) -> u32 {
        self.elapsed_steps
    }

    // Gymnasium's comparisons as it writes them.
    #[allow(clippy::manual_range_contains)]
    fn is_terminal(&self) -> bool {
        let [x, _, theta, _] = self.state;
        x < -X_THRESHOLD || x > X_THRESHOLD || theta < -THETA_THRESHOLD || theta > THETA_THRESHOLD
    }

    /// The equations of motion (Barto, Sutton & Anderson 1983) with Gymnasium's operation
    /// order, so rounding matches the reference to the last bit.
    fn integrate(&mut self, action: usize) {
        let [x, x_dot, theta, theta_dot] = self.state;
        let force = if action == 1 { FORCE_MAG } else { -FORCE_MAG };
        let (sin_theta, cos_theta) = (theta.sin(), theta.cos());
        let temp = (force + POLE_MASS_LENGTH * (theta_dot * theta_dot) * sin_theta) / TOTAL_MASS;
        let theta_acc = (GRAVITY * sin_theta - cos_theta * temp)
            / (HALF_LENGTH * (4.0 / 3.0 - MASS_POLE * (cos_theta * cos_theta) / TOTAL_MASS));
        let x_acc = temp - POLE_MASS_LENGTH * theta_acc * cos_theta / TOTAL_MASS;
        self.state = [
            x + TAU * x_dot,
            x_dot + TAU * x_acc,
            theta + TAU * theta_dot,
            theta_dot + TAU * theta_acc,
        ];
    }
}

/// Watched at the simulation's own rate: one step is TAU seconds.
impl crate::job::Watchable for CartPole {
    const SECONDS_PER_STEP: f64 = TAU;
    const VIEW: crate::job::ViewSpec = crate::job::ViewSpec {
        name: "env/cartpole",
        label: "CartPole",
        kind: crate::job::ViewKind::CartPole,
    };

    fn frame(&self) -> crate::job::View {
        crate::job::View::CartPole {
            state: self.state(),
        }
    }
}

impl Env for CartPole {
    fn obs_dim(&self) -> usize {
        4
    }

    fn n_actions(&self) -> usize {
        2
    }

    fn reset(&mut self, rng: &mut Rng) {
        for component in &mut self.state {
            *component = rng.random_range(-0.05..0.05);
        }
        self.elapsed_steps = 0;
        self.ended = false;
    }

    fn step(&mut self, action: usize, _rng: &mut Rng) -> Result<StepOutcome, EnvError> {
        check_action(action, 2)?;
        if self.ended {
            return Err(EnvError::EpisodeEnded);
        }
        self.integrate(action);
        self.elapsed_steps += 1;
        let terminated = self.is_terminal();
        let truncated = !terminated && self.elapsed_steps >= MAX_EPISODE_STEPS;
        self.ended = terminated || truncated;
        Ok(StepOutcome {
            reward: 1.0,
            terminated,
            truncated,
        })
    }

    fn write_obs(&self, out: &mut [f32]) {
        for (o, &s) in out.iter_mut().zip(&self.state) {
            *o = s as f32;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeded_rng;
    use serde::Deserialize;

    #[derive(Deserialize)]
    struct Reference {
        cases: Vec<Case>,
    }

    #[derive(Deserialize)]
    struct Case {
        initial_state: Vec<f64>,
        steps: Vec<RefStep>,
    }

    #[derive(Deserialize)]
    struct RefStep {
        action: usize,
        obs: Vec<f32>,
        reward: f64,
        terminated: bool,
        truncated: bool,
    }

    #[test]
    fn replays_every_gymnasium_case_exactly() {
        let reference: Reference =
            serde_json::from_str(include_str!("../../testdata/cartpole_v1_gymnasium.json"))
                .unwrap();
        let mut rng = seeded_rng(0);
        let (mut terminated_cases, mut truncated_cases) = (0, 0);
        for (case_index, case) in reference.cases.iter().enumerate() {
            let mut env = CartPole::from_state(&case.initial_state).unwrap();
            for (t, expected) in case.steps.iter().enumerate() {
                let outcome = env.step(expected.action, &mut rng).unwrap();
                assert_eq!(env.obs(), expected.obs, "case {case_index} step {t}");
                assert_eq!(
                    outcome.reward, expected.reward,
                    "case {case_index} step {t}"
                );
                assert_eq!(
                    outcome.terminated, expected.terminated,
                    "case {case_index} step {t}"
                );
                assert_eq!(
                    outcome.truncated, expected.truncated,
                    "case {case_index} step {t}"
                );
            }
            assert!(
                env.ended,
                "case {case_index} should end where the reference ends"
            );
            terminated_cases += usize::from(case.steps.last().unwrap().terminated);
            truncated_cases += usize::from(case.steps.last().unwrap().truncated);
        }
        assert!(terminated_cases > 0 && truncated_cases > 0);
    }

    #[test]
    fn reset_draws_each_component_within_five_hundredths() {
        let mut rng = seeded_rng(7);
        let mut env = CartPole::default();
        let mut spread = [0.0f64; 4];
        for _ in 0..200 {
            env.reset(&mut rng);
            for (s, &v) in spread.iter_mut().zip(&env.state()) {
                assert!((-0.05..0.05).contains(&v));
                *s = s.max(v.abs());
            }
        }
        assert!(
            spread.iter().all(|&s| s > 0.04),
            "reset should cover its interval: {spread:?}"
        );
    }

    #[test]
    fn rejects_bad_actions_states_and_steps_after_the_end() {
        let mut rng = seeded_rng(0);
        let mut env = CartPole::from_state(&[0.0, 0.0, 0.3, 0.0]).unwrap();
        assert_eq!(
            env.step(2, &mut rng),
            Err(EnvError::ActionOutOfRange {
                action: 2,
                n_actions: 2
            })
        );
        assert!(env.step(1, &mut rng).unwrap().terminated);
        assert_eq!(env.step(1, &mut rng), Err(EnvError::EpisodeEnded));
        assert!(matches!(
            CartPole::from_state(&[0.0, f64::NAN, 0.0, 0.0]),
            Err(EnvError::NonFiniteState { name: "x_dot", .. })
        ));
        assert_eq!(
            CartPole::from_state(&[0.0; 3]),
            Err(EnvError::StateLength {
                expected: 4,
                got: 3
            })
        );
    }
}
