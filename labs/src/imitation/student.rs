//! DAgger with the student as the expert. A person cannot act inside a rollout, so the rounds
//! follow Ross, Gordon and Bagnell's choice beta_i = 1 for i = 1 and 0 after: round 1 is the
//! student's own demonstrations (behavioral cloning), and in each later round the learner,
//! fitted to every label so far, drives alone for `labels_per_round` steps, and the student
//! then labels the states it visited.
//!
//! Everything here is a function of the labels given so far and the seed, so a session is
//! rebuilt from what the store holds after a closed tab or a restart: nothing lives only in
//! memory.

use super::bc::{Dataset, GridClone, Imitator, MlpClone, grid_clone_schema, mlp_schema};
use super::dagger::{RoundReport, evaluate, learner_states};
use super::experts::CartPoleController;
use super::lab::{GridLab, Setting, cartpole_bc_on_the_same_labels, checked, mean_return};
use crate::Rng;
use crate::env::cartpole::CartPole;
use crate::env::gridworld::{GridLayout, GridMap};
use crate::imitation::trajectory::Trajectory;
use crate::job::GridLayers;
use crate::params::{ParamSpec, ParamValues};
use serde::Serialize;

/// A session's parameters, shared by the page, the API and validation.
pub fn schema(on_gridworld: bool) -> Vec<ParamSpec> {
    let rounds = vec![
        ParamSpec::integer(
            "rounds",
            5.0,
            2.0,
            100.0,
            "rounds, the first being your demonstrations",
        ),
        ParamSpec::integer(
            "labels_per_round",
            if on_gridworld { 10.0 } else { 50.0 },
            1.0,
            1000.0,
            "states of the learner's rollout you label in each round",
        ),
        ParamSpec::integer(
            "evaluation_episodes",
            20.0,
            1.0,
            10_000.0,
            "episodes the learner plays after each round to measure its return",
        ),
    ];
    // A student's own demonstrations are short ways on small maps, where only a table of
    // counts follows them closely.
    let learner = if on_gridworld {
        grid_clone_schema()
            .into_iter()
            .map(|spec| match spec.name {
                "tabular_clone" => spec.with_default(1.0),
                _ => spec,
            })
            .collect()
    } else {
        mlp_schema()
    };
    rounds.into_iter().chain(learner).collect()
}

/// One finished round, with the scripted expert as the yardstick: the learner's disagreement
/// with it on the learner's own states, and behavioral cloning of it on as many labels.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StudentRound {
    #[serde(flatten)]
    pub round: RoundReport,
    pub bc_return: f64,
    /// The mean return of the student's demonstrations.
    pub demonstrator_return: f64,
}

enum Ground {
    Grid(Box<GridLab>),
    CartPole,
}

pub struct StudentDagger {
    ground: Ground,
    demonstrations: Dataset,
    demonstrator_return: f64,
    params: ParamValues,
    seed: u64,
}

impl StudentDagger {
    /// A session on the student's `demonstrations` (round 1), which the setting must carry.
    pub fn new(setting: Setting, params: &ParamValues, seed: u64) -> Result<Self, String> {
        let missing =
            || "DAgger with you as the expert starts from your demonstrations".to_string();
        let (ground, demonstrations) = match setting {
            Setting::Gridworld {
                layout,
                demonstrations,
            } => {
                let lab = GridLab::new(layout, params)?;
                let given = checked(demonstrations.ok_or_else(missing)?, &lab.env)?;
                (Ground::Grid(Box::new(lab)), given)
            }
            Setting::CartPole { demonstrations } => {
                let given = checked(demonstrations.ok_or_else(missing)?, &CartPole::default())?;
                (Ground::CartPole, given)
            }
        };
        if demonstrations.iter().all(|d| d.is_empty()) {
            return Err(missing());
        }
        Ok(StudentDagger {
            ground,
            demonstrations: Dataset::from_trajectories(&demonstrations),
            demonstrator_return: mean_return(&demonstrations),
            params: params.clone(),
            seed,
        })
    }

    /// A session on CartPole (no map) or on the gridworld `map_text` spells out: how a stored
    /// or exported session is rebuilt.
    pub fn on(
        map_text: Option<&str>,
        demonstrations: Vec<Trajectory>,
        params: &ParamValues,
        seed: u64,
    ) -> Result<Self, String> {
        let layout = map_text
            .map(|text| GridMap::parse(text).map(GridLayout::new))
            .transpose()
            .map_err(|e| format!("its map: {e}"))?;
        let demonstrations = Some(demonstrations);
        let setting = match &layout {
            Some(layout) => Setting::Gridworld {
                layout,
                demonstrations,
            },
            None => Setting::CartPole { demonstrations },
        };
        StudentDagger::new(setting, params, seed)
    }

    pub fn rounds(&self) -> usize {
        self.params.usize("rounds")
    }

    pub fn n_actions(&self) -> usize {
        match self.ground {
            Ground::Grid(_) => 4,
            Ground::CartPole => 2,
        }
    }

    /// Each round draws from its own stream, so rebuilding a round repeats it exactly.
    fn rng(&self, round: usize) -> Rng {
        crate::seeded_rng(self.seed ^ (round as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
    }

    /// The stream a round's report fits and measures its learner with: not the one
    /// `states_to_label` uses for the next round.
    fn report_rng(&self, round: usize) -> Rng {
        self.rng(round + 1_000_000)
    }

    /// On a gridworld, once round `round` is labelled: the learner its report measured, on the
    /// map, with every state it has a label for framed.
    pub fn learner_on_the_map(&self, round: usize, labels: &Dataset) -> Option<GridLayers> {
        let Ground::Grid(lab) = &self.ground else {
            return None;
        };
        let data = self.aggregate(labels);
        let mut learner = GridClone::for_layout(&lab.layout, &self.params);
        learner.fit(&data, &mut self.report_rng(round));
        Some(GridLayers {
            policy: Some(learner.rows()),
            highlighted: data.labelled_states(),
            ..GridLayers::default()
        })
    }

    /// The demonstrations and then every label given so far.
    fn aggregate(&self, labels: &Dataset) -> Dataset {
        let mut data = self.demonstrations.clone();
        for (obs, &action) in labels.obs.iter().zip(&labels.acts) {
            data.push(obs.clone(), action);
        }
        data
    }

    fn learner(&self, data: &Dataset, rng: &mut Rng) -> Box<dyn Imitator> {
        let mut learner: Box<dyn Imitator> = match &self.ground {
            Ground::Grid(lab) => Box::new(GridClone::for_layout(&lab.layout, &self.params)),
            Ground::CartPole => Box::new(MlpClone::new(4, 2, self.params.clone(), rng)),
        };
        learner.fit(data, rng);
        learner
    }

    /// Round `round` (2, 3, ...): the learner fitted to the demonstrations and `labels` (all
    /// the earlier rounds'), and the states it visits driving alone, for the student to label.
    pub fn states_to_label(&self, round: usize, labels: &Dataset) -> Vec<Vec<f32>> {
        let mut rng = self.rng(round);
        let mut learner = self.learner(&self.aggregate(labels), &mut rng);
        let steps = self.params.usize("labels_per_round");
        match &self.ground {
            Ground::Grid(lab) => {
                let limit = lab.layout.map.time_limit as usize;
                learner_states(
                    &mut lab.env.clone(),
                    learner.as_mut(),
                    steps,
                    limit,
                    &mut rng,
                )
            }
            Ground::CartPole => learner_states(
                &mut CartPole::default(),
                learner.as_mut(),
                steps,
                500,
                &mut rng,
            ),
        }
    }

    /// Once round `round` is labelled (`labels` holding every round's labels so far, `asked`
    /// of them this round's; round 1 asks none): the learner refitted and measured.
    pub fn report(&self, round: usize, labels: &Dataset, asked: usize) -> StudentRound {
        let mut rng = self.report_rng(round);
        let data = self.aggregate(labels);
        let mut learner = self.learner(&data, &mut rng);
        let episodes = self.params.usize("evaluation_episodes");
        let ((learner_return, disagreement), bc_return) = match &self.ground {
            Ground::Grid(lab) => {
                let limit = lab.layout.map.time_limit as usize;
                let mut env = lab.env.clone();
                let measured = evaluate(
                    &mut env,
                    learner.as_mut(),
                    &lab.expert,
                    episodes,
                    limit,
                    &mut rng,
                );
                let bc = lab.bc_on_the_same_labels(&mut env, data.len(), &self.params, &mut rng);
                (measured, bc)
            }
            Ground::CartPole => {
                let mut env = CartPole::default();
                let measured = evaluate(
                    &mut env,
                    learner.as_mut(),
                    &CartPoleController,
                    episodes,
                    500,
                    &mut rng,
                );
                let bc = cartpole_bc_on_the_same_labels(data.len(), &self.params, &mut rng);
                (measured, bc)
            }
        };
        StudentRound {
            round: RoundReport {
                round,
                beta: if round == 1 { 1.0 } else { 0.0 },
                dataset_size: data.len(),
                labels: asked,
                learner_return,
                disagreement,
            },
            bc_return,
            demonstrator_return: self.demonstrator_return,
        }
    }
}

impl StudentDagger {
    /// A session again from its labels (`labelled[k]`: round k + 2's states and answers, in the
    /// order asked): each round's states checked against those the learner visits, and every
    /// round's report, round 1 first. What `policylab dagger --student FILE` prints.
    pub fn replay(&self, labelled: &[Vec<(Vec<f32>, usize)>]) -> Result<Vec<StudentRound>, String> {
        let mut labels = Dataset::default();
        let mut reports = vec![self.report(1, &labels, 0)];
        for (k, round) in labelled.iter().enumerate() {
            let number = k + 2;
            let asked = self.states_to_label(number, &labels);
            let same = asked.len() == round.len()
                && asked
                    .iter()
                    .zip(round)
                    .all(|(state, (obs, _))| state == obs);
            if !same {
                return Err(format!(
                    "round {number}: the states labelled are not those this session's learner \
                     visits (the file was edited, or made by another version)"
                ));
            }
            for (position, (obs, action)) in round.iter().enumerate() {
                if *action >= self.n_actions() {
                    return Err(format!(
                        "round {number}, label {position}: action {action} is not one of 0 to {}",
                        self.n_actions() - 1
                    ));
                }
                labels.push(obs.clone(), *action);
            }
            reports.push(self.report(number, &labels, round.len()));
        }
        Ok(reports)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::{Features, GridLayout, Gridworld};
    use crate::env::maps;
    use crate::imitation::experts::GridExpert;

    fn station() -> GridLayout {
        GridLayout::new(maps::named("station").unwrap())
    }

    /// A session on `episodes` of the scripted expert's demonstrations, `labels_per_round`
    /// labels a round, measured over 200 episodes.
    fn session(layout: &GridLayout, episodes: usize, labels_per_round: f64) -> StudentDagger {
        let expert = GridExpert::new(layout, 0.98, 0.0).unwrap();
        let mut env = Gridworld::new(layout.map.clone(), Features::OneHot);
        let demonstrations = expert.demonstrate(&mut env, episodes, &mut crate::seeded_rng(9));
        let mut params = ParamValues::defaults(schema(true));
        params.set("labels_per_round", labels_per_round).unwrap();
        params.set("evaluation_episodes", 200.0).unwrap();
        let setting = Setting::Gridworld {
            layout,
            demonstrations: Some(demonstrations),
        };
        StudentDagger::new(setting, &params, 3).unwrap()
    }

    #[test]
    fn a_round_rebuilt_from_the_same_labels_asks_for_the_same_states() {
        let layout = station();
        let (first, again) = (session(&layout, 1, 10.0), session(&layout, 1, 10.0));
        let labels = Dataset::default();
        let asked = first.states_to_label(2, &labels);
        assert_eq!(asked.len(), 10);
        assert_eq!(asked, again.states_to_label(2, &labels));
        assert_ne!(asked, first.states_to_label(3, &labels), "rounds differ");
    }

    /// A student who answers as the optimal policy would: every round's states are the
    /// learner's own, and the learner, taught there, disagrees with the expert on its own
    /// states less than half as often as the clone of one demonstration.
    #[test]
    fn labels_on_the_learners_own_states_bring_it_closer_to_the_expert() {
        let layout = station();
        let dagger = session(&layout, 1, 100.0);
        let expert = GridExpert::new(&layout, 0.98, 0.0).unwrap();
        let mut labels = Dataset::default();
        let first = dagger.report(1, &labels, 0);
        for round in 2..=dagger.rounds() {
            for obs in dagger.states_to_label(round, &labels) {
                let state = obs[0] as usize;
                assert!(state < layout.n_states());
                labels.push(obs, expert.label(state));
            }
        }
        let last = dagger.report(dagger.rounds(), &labels, 100);
        assert_eq!(last.round.dataset_size, first.round.dataset_size + 400);
        assert!(
            last.round.disagreement < first.round.disagreement / 2.0,
            "{first:?} {last:?}"
        );
    }

    /// What a session's recording draws after a round: every state with a label so far framed
    /// (the demonstrated ones and the student's), and the learner taking a label where it has
    /// one state's only label.
    #[test]
    fn the_learner_on_the_map_frames_every_labelled_state_and_follows_its_label() {
        let layout = station();
        let dagger = session(&layout, 1, 10.0);
        let mut labels = Dataset::default();
        let asked = dagger.states_to_label(2, &labels);
        for obs in &asked {
            labels.push(obs.clone(), 3);
        }
        let layers = dagger.learner_on_the_map(2, &labels).unwrap();
        let data = dagger.aggregate(&labels);
        let counts = data.state_action_counts(layout.n_states(), 4);
        let labelled: Vec<usize> = (0..layout.n_states())
            .filter(|&s| counts.row(s).sum() > 0.0)
            .collect();
        assert_eq!(layers.highlighted, labelled);
        let policy = layers.policy.unwrap();
        assert_eq!(policy.len(), layout.n_states());
        let only_left: Vec<usize> = labelled
            .iter()
            .copied()
            .filter(|&s| {
                data.obs
                    .iter()
                    .zip(&data.acts)
                    .all(|(o, &a)| o[0] as usize != s || a == 3)
            })
            .collect();
        assert!(!only_left.is_empty());
        for state in only_left {
            let greedy = (0..4).max_by(|&a, &b| policy[state][a].total_cmp(&policy[state][b]));
            assert_eq!(greedy, Some(3), "state {state}: {:?}", policy[state]);
        }
    }

    #[test]
    fn a_replayed_session_reports_what_it_did_and_refuses_states_it_never_asked() {
        let layout = station();
        let dagger = session(&layout, 1, 10.0);
        let mut labels = Dataset::default();
        let mut rounds = Vec::new();
        let mut reports = vec![dagger.report(1, &labels, 0)];
        for round in 2..=3 {
            let answered: Vec<(Vec<f32>, usize)> = dagger
                .states_to_label(round, &labels)
                .into_iter()
                .enumerate()
                .map(|(i, obs)| (obs, i % 4))
                .collect();
            for (obs, action) in &answered {
                labels.push(obs.clone(), *action);
            }
            reports.push(dagger.report(round, &labels, answered.len()));
            rounds.push(answered);
        }
        assert_eq!(dagger.replay(&rounds).unwrap(), reports);
        rounds[1][0].0 = vec![0.0];
        let error = dagger.replay(&rounds).unwrap_err();
        assert!(error.starts_with("round 3:"), "{error}");
    }

    #[test]
    fn a_session_needs_the_students_demonstrations() {
        let layout = station();
        let params = ParamValues::defaults(schema(true));
        let setting = Setting::Gridworld {
            layout: &layout,
            demonstrations: None,
        };
        let error = StudentDagger::new(setting, &params, 0).err().unwrap();
        assert!(error.contains("your demonstrations"), "{error}");
    }
}
