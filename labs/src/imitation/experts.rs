//! Scripted experts, for comparison with a student's demonstrations and as DAgger's labeller:
//! on a gridworld the optimal policy of value iteration, on CartPole a hand-written controller.

use super::dagger::Expert;
use super::trajectory::{Trajectory, record};
use crate::Rng;
use crate::env::cartpole::CartPole;
use crate::env::gridworld::{GridLayout, Gridworld};
use crate::tabular::policy_evaluation::SolveError;
use crate::tabular::value_iteration::value_iteration;
use rand::Rng as _;

/// The optimal gridworld policy (greedy in the optimal Q, ties to the first of up, right,
/// down, left), acting at random with probability `noise` when it demonstrates.
#[derive(Debug, Clone)]
pub struct GridExpert {
    actions: Vec<usize>,
    noise: f64,
}

impl GridExpert {
    pub fn new(layout: &GridLayout, gamma: f64, noise: f64) -> Result<Self, SolveError> {
        let solution = value_iteration(&layout.model(), gamma, 1e-10, 1_000_000)?;
        let actions = solution
            .policy
            .row_iter()
            .map(|row| row.iter().position(|&p| p == 1.0).unwrap_or(0))
            .collect();
        Ok(GridExpert { actions, noise })
    }

    /// The expert's answer in `state`: what DAgger labels with.
    pub fn label(&self, state: usize) -> usize {
        self.actions[state]
    }

    /// The action it demonstrates: its answer, or with probability `noise` a random one.
    pub fn act(&self, state: usize, rng: &mut Rng) -> usize {
        if self.noise > 0.0 && rng.random::<f64>() < self.noise {
            rng.random_range(0..4)
        } else {
            self.label(state)
        }
    }

    pub fn demonstrate(
        &self,
        env: &mut Gridworld,
        episodes: usize,
        rng: &mut Rng,
    ) -> Vec<Trajectory> {
        let limit = env.layout().map.time_limit as usize;
        (0..episodes)
            .map(|_| record(env, limit, rng, |e, rng| self.act(e.state(), rng)))
            .collect()
    }
}

impl Expert<Gridworld> for GridExpert {
    fn label(&self, env: &Gridworld) -> usize {
        self.label(env.state())
    }

    fn act(&self, env: &Gridworld, rng: &mut Rng) -> usize {
        self.act(env.state(), rng)
    }
}

/// The hand-written controller below, as DAgger's labeller.
pub struct CartPoleController;

impl Expert<CartPole> for CartPoleController {
    fn label(&self, env: &CartPole) -> usize {
        cartpole_controller(env.state())
    }
}

/// A hand-written CartPole controller: push towards the side the pole is falling to, judged
/// by the angle and, ahead of it, the angular velocity, with a little of the cart's drift so
/// it stays on the track. It balances for the full 500 steps from Gymnasium's start states.
pub fn cartpole_controller(state: [f64; 4]) -> usize {
    let [x, x_dot, theta, theta_dot] = state;
    usize::from(theta + 0.5 * theta_dot + 0.01 * x + 0.1 * x_dot > 0.0)
}

pub fn demonstrate_cartpole(episodes: usize, rng: &mut Rng) -> Vec<Trajectory> {
    let mut env = CartPole::default();
    (0..episodes)
        .map(|_| record(&mut env, 500, rng, |e, _| cartpole_controller(e.state())))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::Features;
    use crate::env::maps;

    #[test]
    fn the_cartpole_controller_balances_every_episode() {
        let demos = demonstrate_cartpole(20, &mut crate::seeded_rng(4));
        for demo in &demos {
            assert_eq!(demo.len(), 500, "fell after {} steps", demo.len());
        }
    }

    #[test]
    fn the_noiseless_grid_expert_walks_the_shortest_way() {
        let map = maps::named("small").unwrap();
        let mut env = Gridworld::new(map, Features::OneHot);
        let expert = GridExpert::new(env.layout(), 0.98, 0.0).unwrap();
        let demos = expert.demonstrate(&mut env, 3, &mut crate::seeded_rng(0));
        for demo in demos {
            assert!(demo.terminal && demo.len() == 8, "{demo:?}");
        }
        let noisy = GridExpert::new(env.layout(), 0.98, 0.5).unwrap();
        let lengths: usize = noisy
            .demonstrate(&mut env, 20, &mut crate::seeded_rng(0))
            .iter()
            .map(Trajectory::len)
            .sum();
        assert!(lengths > 20 * 8, "noise makes the way longer: {lengths}");
    }
}
