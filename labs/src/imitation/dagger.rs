//! DAgger (Ross, Gordon and Bagnell 2011): roll out a mixture of the expert and the learner,
//! ask the expert what it would have done in every state the mixture visited, add those labels
//! to everything gathered so far, and retrain. The learner so sees, and is corrected on, the
//! states its own mistakes lead to, which behavioral cloning never shows it.

use super::bc::{Dataset, Imitator};
use super::trajectory::Demonstrated;
use crate::Rng;
use rand::Rng as _;
use serde::Serialize;

/// beta_i, the chance that the expert acts at a step of round i; beta_1 = 1, so round 1 is
/// behavioral cloning on the expert's own states.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BetaSchedule {
    /// beta_i = beta for i > 1.
    Constant(f64),
    /// beta_i = 1 - (i - 1) / rounds.
    Linear { rounds: usize },
    /// beta_i = p^(i - 1).
    Exponential(f64),
}

impl BetaSchedule {
    pub fn beta(self, round: usize) -> f64 {
        if round <= 1 {
            return 1.0;
        }
        match self {
            BetaSchedule::Constant(beta) => beta,
            BetaSchedule::Linear { rounds } => {
                (1.0 - (round - 1) as f64 / rounds.max(1) as f64).max(0.0)
            }
            BetaSchedule::Exponential(p) => p.powi(round as i32 - 1),
        }
    }
}

/// Who labels and who demonstrates: the expert's answer in the environment's current state,
/// and the action it takes when it is the one acting (its answer, possibly with noise).
pub trait Expert<E> {
    fn label(&self, env: &E) -> usize;
    fn act(&self, env: &E, rng: &mut Rng) -> usize {
        let _ = rng;
        self.label(env)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RoundReport {
    pub round: usize,
    pub beta: f64,
    /// Labels gathered in all rounds so far.
    pub dataset_size: usize,
    /// Labels asked for in this round.
    pub labels: usize,
    /// The retrained learner's mean return over the evaluation episodes.
    pub learner_return: f64,
    /// The share of the learner's own steps (in those episodes) where it differs from the expert.
    pub disagreement: f64,
}

pub struct Dagger<E, I> {
    pub env: E,
    pub learner: I,
    pub data: Dataset,
    pub schedule: BetaSchedule,
    /// Steps rolled out (and labelled) per round. An episode a round leaves unfinished goes on
    /// in the next round, so small rounds still reach the states late in an episode.
    pub labels_per_round: usize,
    pub evaluation_episodes: usize,
    pub max_steps: usize,
    round: usize,
    /// Steps taken in the episode under way, if one is.
    episode_steps: Option<usize>,
}

impl<E: Demonstrated, I: Imitator> Dagger<E, I> {
    pub fn new(env: E, learner: I, schedule: BetaSchedule, max_steps: usize) -> Self {
        Dagger {
            env,
            learner,
            data: Dataset::default(),
            schedule,
            labels_per_round: max_steps,
            evaluation_episodes: 10,
            max_steps,
            round: 0,
            episode_steps: None,
        }
    }

    /// One round: roll out pi_i = beta_i expert + (1 - beta_i) learner (chosen per step) for
    /// `labels_per_round` steps, label every visited state, aggregate, retrain on all labels,
    /// and measure the new learner.
    pub fn round(&mut self, expert: &dyn Expert<E>, rng: &mut Rng) -> RoundReport {
        self.round += 1;
        let beta = self.schedule.beta(self.round);
        let before = self.data.len();
        for _ in 0..self.labels_per_round {
            let steps = match self.episode_steps {
                Some(steps) => steps,
                None => {
                    self.env.reset(rng);
                    0
                }
            };
            let obs = self.env.recorded_obs();
            self.data.push(obs.clone(), expert.label(&self.env));
            let action = if rng.random::<f64>() < beta {
                expert.act(&self.env, rng)
            } else {
                self.learner.act(&obs, rng)
            };
            let outcome = self.env.step(action, rng).expect("actions in range");
            let going_on = !outcome.episode_ended() && steps + 1 < self.max_steps;
            self.episode_steps = going_on.then_some(steps + 1);
        }
        self.learner.fit(&self.data, rng);
        let (learner_return, disagreement) = self.evaluate(expert, rng);
        RoundReport {
            round: self.round,
            beta,
            dataset_size: self.data.len(),
            labels: self.data.len() - before,
            learner_return,
            disagreement,
        }
    }

    /// The learner alone: its mean return, and how often it differs from the expert on the
    /// states it reaches itself.
    pub fn evaluate(&mut self, expert: &dyn Expert<E>, rng: &mut Rng) -> (f64, f64) {
        // On a copy: the episode a round left unfinished goes on in the next round.
        let mut env = self.env.clone();
        let (episodes, steps) = (self.evaluation_episodes, self.max_steps);
        evaluate(&mut env, &mut self.learner, expert, episodes, steps, rng)
    }
}

/// The states `learner` visits driving alone for `steps` steps, a new episode whenever one
/// ends or reaches `max_steps`: what a person labels, after the fact, in a round of DAgger with
/// a person as the expert (who cannot act inside the rollout).
pub fn learner_states<E: Demonstrated>(
    env: &mut E,
    learner: &mut dyn Imitator,
    steps: usize,
    max_steps: usize,
    rng: &mut Rng,
) -> Vec<Vec<f32>> {
    let mut states = Vec::with_capacity(steps);
    let mut episode_steps = max_steps;
    while states.len() < steps {
        if episode_steps >= max_steps {
            env.reset(rng);
            episode_steps = 0;
        }
        let obs = env.recorded_obs();
        let action = learner.act(&obs, rng);
        states.push(obs);
        let outcome = env.step(action, rng).expect("actions in range");
        episode_steps = if outcome.episode_ended() {
            max_steps
        } else {
            episode_steps + 1
        };
    }
    states
}

/// `learner` acting alone for `episodes`: its mean return, and the share of its steps where
/// its action differs from the expert's answer.
pub fn evaluate<E: Demonstrated>(
    env: &mut E,
    learner: &mut dyn Imitator,
    expert: &dyn Expert<E>,
    episodes: usize,
    max_steps: usize,
    rng: &mut Rng,
) -> (f64, f64) {
    let (mut total, mut steps, mut differ) = (0.0, 0usize, 0usize);
    for _ in 0..episodes {
        env.reset(rng);
        for _ in 0..max_steps {
            let action = learner.act(&env.recorded_obs(), rng);
            differ += usize::from(action != expert.label(env));
            steps += 1;
            let outcome = env.step(action, rng).expect("actions in range");
            total += outcome.reward;
            if outcome.episode_ended() {
                break;
            }
        }
    }
    (
        total / episodes.max(1) as f64,
        differ as f64 / steps.max(1) as f64,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::{Features, Gridworld};
    use crate::env::maps;
    use crate::imitation::bc::TabularClone;
    use crate::imitation::experts::GridExpert;
    use std::collections::BTreeSet;

    #[test]
    fn dagger_labels_the_states_the_learner_strays_into_and_learns_the_task() {
        // Over four seeds: how many states the learner strays into varies (1 to 5 measured).
        for seed in 0..4 {
            dagger_run(seed);
        }
    }

    fn dagger_run(seed: u64) {
        let mut env = Gridworld::new(maps::named("small").unwrap(), Features::OneHot);
        let expert = GridExpert::new(env.layout(), 0.98, 0.0).unwrap();
        let mut rng = crate::seeded_rng(seed);
        let demonstrated: BTreeSet<usize> = expert
            .demonstrate(&mut env, 1, &mut rng)
            .iter()
            .flat_map(|t| t.obs.iter().map(|o| o[0] as usize))
            .collect();
        // A learner with a heavy prior acts half at random where it has few labels.
        let learner = TabularClone::new(env.layout().n_states(), 4, 1.0);
        let mut dagger = Dagger::new(env, learner, BetaSchedule::Constant(0.5), 100);
        dagger.labels_per_round = 20;
        let reports: Vec<RoundReport> = (0..15).map(|_| dagger.round(&expert, &mut rng)).collect();
        let labelled: BTreeSet<usize> = dagger.data.obs.iter().map(|o| o[0] as usize).collect();
        assert!(
            labelled.difference(&demonstrated).count() >= 1,
            "DAgger labelled {labelled:?}, the expert alone visits {demonstrated:?}"
        );
        let (first, last) = (reports[0], reports[14]);
        assert_eq!(last.dataset_size, 15 * 20);
        assert!(last.disagreement < first.disagreement, "{reports:?}");
        assert!(last.learner_return > 0.5, "the goal pays 1: {reports:?}");
    }

    #[test]
    fn the_schedules_start_with_the_expert_and_hand_over() {
        for schedule in [
            BetaSchedule::Constant(0.3),
            BetaSchedule::Linear { rounds: 4 },
            BetaSchedule::Exponential(0.5),
        ] {
            assert_eq!(schedule.beta(1), 1.0, "{schedule:?}");
        }
        assert_eq!(BetaSchedule::Constant(0.3).beta(7), 0.3);
        assert_eq!(BetaSchedule::Linear { rounds: 4 }.beta(3), 0.5);
        assert_eq!(BetaSchedule::Linear { rounds: 4 }.beta(9), 0.0);
        assert_eq!(BetaSchedule::Exponential(0.5).beta(3), 0.25);
    }
}
